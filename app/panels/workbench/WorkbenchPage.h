#pragma once
// One page of the experimenter's workbench: the editors of one stage's parameters, bound to
// the request. Every edit goes through the workbench's commit (the RequestModel's validation;
// a refusal is shown by the workbench, which then syncs every page back to the request), so a
// page holds no copy of the request and no range of its own: its spin, check and combo boxes
// are FieldEditors bound by path to sim_core's field table.
#include "FieldEditors.h"
#include "sar/Snapshot.h"
#include "study/EffectPreset.h"

#include <QWidget>

#include <memory>
#include <vector>

class QComboBox;
class QLabel;

namespace sarsnap::app {

class RequestModel;

class WorkbenchPage : public QWidget {
    Q_OBJECT
public:
    using Commit = FieldEditors::Commit;
    /// `commit` offers a candidate request (the workbench's); `sections` are the effect sections
    /// the page edits, which "Reset section" puts back to the base preset's values (none: the
    /// page has nothing to reset).
    WorkbenchPage(RequestModel* model, Commit commit, std::vector<core::EffectSection> sections, QWidget* parent = nullptr);

    const std::vector<core::EffectSection>& sections() const { return sections_; }
    /// The request -> this page's editors (without emitting edits): after every change of the
    /// request, and after a refusal so that the editor goes back to the request's value.
    virtual void sync();
    /// The snapshot the workbench previews (nullptr: none).
    virtual void showSnapshot(const std::shared_ptr<const core::Snapshot>& snapshot);

signals:
    /// Something the preview draws changed (an overlay switched on or off).
    void previewChanged();

protected:
    RequestModel* model() const { return model_; }
    const core::SnapshotRequest& request() const;
    /// Offers `candidate`; returns whether it was applied.
    bool commit(const core::SnapshotRequest& candidate) const { return commit_(candidate); }
    FieldEditors& fields() { return fields_; }
    /// A word-wrapped explanatory label.
    static QLabel* note(const QString& text);
    /// `box` sized by a short text rather than its longest item (the popup still shows whole
    /// items), so that the page fits beside the preview; returns it.
    static QComboBox* narrow(QComboBox* box);
    /// "path: allowed range" of a request field, for a note.
    static QString rangeTip(const char* path);

private:
    RequestModel* model_;
    Commit commit_;
    std::vector<core::EffectSection> sections_;
    FieldEditors fields_;
};

} // namespace sarsnap::app
