#pragma once
// The history strip: this session's snapshots in a thin horizontal list (thumbnail, time,
// scale, altitude, heading, mode), one tile per geometry with its noise/mode variants in a
// combo beside the strip. Selecting a tile or variant asks for it to be recalled.
#include "panels/HistoryModel.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QListView;

namespace sarsnap::app {

class HistoryPanel : public QWidget {
    Q_OBJECT
public:
    explicit HistoryPanel(QWidget* parent = nullptr);

    HistoryModel* model() const { return model_; }
    QListView* list() const { return list_; }
    QComboBox* variantCombo() const { return variants_; }

    /// Adds a new snapshot (see HistoryModel::add) and selects it without recalling it.
    HistoryModel::Place add(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time);
    void clear();
    /// Selects the entry of `request` without emitting (nothing when absent).
    void select(const core::SnapshotRequest& request);

signals:
    /// Variant `variant` of entry `row` was selected (its snapshot may be null: see HistoryModel).
    void recallRequested(int row, int variant);

private:
    void selectRow(int row, int variant);
    void rebuildVariants(int row);
    HistoryModel* model_;
    QListView* list_;
    QComboBox* variants_;
    QLabel* variantsLabel_;
    bool selecting_ = false;
};

} // namespace sarsnap::app
