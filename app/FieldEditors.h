#pragma once
// Editors bound to a request field by its path (sim_core's sar/RequestFields.h): the field's
// type picks the widget, its range, unit, step and description set the editor, and the
// field's getter and setter move values between the request and the editor. A panel lays
// them out; it writes no range, getter or setter of its own.
#include "sar/SnapshotRequest.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QWidget;

namespace sarsnap::core {
struct RequestField;
}

namespace sarsnap::app {

class RequestModel;

class FieldEditors {
public:
    /// Offers a candidate request (the current one with one edit); returns whether it was applied.
    using Commit = std::function<bool(const core::SnapshotRequest&)>;
    FieldEditors(RequestModel* model, Commit commit);

    /// A spin box for a Number field (decimals from the field's step).
    QDoubleSpinBox* number(const char* path);
    /// A spin box for an Integer field.
    QSpinBox* integer(const char* path);
    QCheckBox* check(const char* path, const QString& text);
    /// A combo box for a Choice field; `labels` in the order of the field's choices.
    QComboBox* choice(const char* path, const QStringList& labels);

    /// Every editor made here shows the model's request (signals blocked).
    void sync() const;

    /// "path: range" for a tooltip.
    static QString rangeTip(const core::RequestField& f);
    /// Marks `editor` as the editor of the field at `path` (property "requestField"), for a
    /// panel that lays out an editor of its own kind (a combo of the report's scales, say).
    static void tag(QWidget* editor, const char* path);

private:
    void bind(QWidget* editor, const core::RequestField& f);
    void edit(const core::RequestField& f, double value) const;

    RequestModel* model_;
    Commit commit_;
    struct Bound {
        QWidget* widget;
        const core::RequestField* field;
    };
    std::vector<Bound> bound_;
};

} // namespace sarsnap::app
