#include "panels/HistoryPanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListView>
#include <QVBoxLayout>

namespace sarsnap::app {

HistoryPanel::HistoryPanel(QWidget* parent) : QWidget(parent), model_(new HistoryModel(this))
{
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(4, 2, 4, 2);
    list_ = new QListView(this);
    list_->setModel(model_);
    list_->setViewMode(QListView::ListMode);
    list_->setFlow(QListView::LeftToRight);
    list_->setWrapping(false);
    list_->setIconSize(QSize(56, 56));
    list_->setSpacing(3);
    list_->setUniformItemSizes(false);
    list_->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    list_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setFixedHeight(86);
    list_->setToolTip(tr("This session's snapshots, one per geometry; select one to recall it and its settings"));
    row->addWidget(list_, 1);
    auto* side = new QVBoxLayout;
    variantsLabel_ = new QLabel(tr("Variants"), this);
    variants_ = new QComboBox(this);
    variants_->setToolTip(tr("Noise and mode variants of the selected geometry"));
    variants_->setMinimumContentsLength(28);
    side->addWidget(variantsLabel_);
    side->addWidget(variants_);
    side->addStretch();
    row->addLayout(side);
    variants_->setEnabled(false);
    connect(list_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& i) {
        if (!i.isValid()) return;
        rebuildVariants(i.row());
        if (!selecting_) emit recallRequested(i.row(), model_->entry(i.row()).current);
    });
    connect(variants_, &QComboBox::currentIndexChanged, this, [this](int v) {
        const QModelIndex i = list_->currentIndex();
        if (selecting_ || !i.isValid() || v < 0) return;
        model_->setCurrentVariant(i.row(), v);
        emit recallRequested(i.row(), v);
    });
}

HistoryModel::Place HistoryPanel::add(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time)
{
    const HistoryModel::Place at = model_->add(std::move(snapshot), time);
    selectRow(at.row, at.variant);
    return at;
}

void HistoryPanel::clear()
{
    model_->clear();
    rebuildVariants(-1);
}

void HistoryPanel::select(const core::SnapshotRequest& request)
{
    const HistoryModel::Place at = model_->find(request);
    if (at.row >= 0 && at.variant >= 0) {
        model_->setCurrentVariant(at.row, at.variant);
        selectRow(at.row, at.variant);
    } else {
        selecting_ = true;
        list_->selectionModel()->clearCurrentIndex();
        list_->clearSelection();
        selecting_ = false;
    }
}

void HistoryPanel::selectRow(int row, int variant)
{
    if (row < 0) return;
    selecting_ = true;
    list_->setCurrentIndex(model_->index(row));
    list_->scrollTo(model_->index(row));
    rebuildVariants(row);
    if (variant >= 0) variants_->setCurrentIndex(variant);
    selecting_ = false;
}

void HistoryPanel::rebuildVariants(int row)
{
    const bool was = selecting_;
    selecting_ = true;
    variants_->clear();
    if (row >= 0) {
        const auto& e = model_->entry(row);
        for (int v = 0; v < static_cast<int>(e.variants.size()); ++v) variants_->addItem(model_->variantLabel(row, v));
        variants_->setCurrentIndex(e.current);
    }
    variants_->setEnabled(variants_->count() > 1);
    selecting_ = was;
}

} // namespace sarsnap::app
