#include "NoisePage.h"

#include "NoiseHistogram.h"
#include "RadarModeTableModel.h"
#include "RequestModel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace sarsnap::app {

NoisePage::NoisePage(RequestModel* model, Commit offer, QWidget* parent)
    : WorkbenchPage(model, std::move(offer), {core::EffectSection::Noise}, parent)
{
    auto* v = new QVBoxLayout(this);
    v->addWidget(note(tr("Rayleigh speckle by radar mode. Pick a mode by its row. Every row's sigma and threshold can be edited: "
                         "the current mode's become the request's own noise values (%1 and %2); another row's become the request's "
                         "copy of the mode table (radarModes, bold), used when that mode is chosen and saved with the session.")
                          .arg(rangeTip("params.noise.sigma"), rangeTip("params.noise.threshold"))));
    modes_ = new RadarModeTableModel(
        model, [this](const core::SnapshotRequest& c) { return commit(c); }, this);
    view_ = new QTableView;
    view_->setObjectName("modeTable");
    view_->setModel(modes_);
    view_->horizontalHeader()->setStretchLastSection(true);
    view_->verticalHeader()->setVisible(false);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setMinimumHeight(150);
    v->addWidget(view_);
    connect(view_, &QTableView::clicked, this, [this](const QModelIndex& index) { modes_->chooseMode(index.row()); });
    auto* row = new QHBoxLayout;
    modeValues_ = new QPushButton(tr("Use the mode's values"));
    modeValues_->setToolTip(tr("Sigma and threshold back to the radar mode's (-1 in the request)"));
    connect(modeValues_, &QPushButton::clicked, this, [this] {
        core::SnapshotRequest c = request();
        c.params.noise.sigma = -1;
        c.params.noise.threshold = -1;
        commit(c);
    });
    row->addWidget(modeValues_);
    auto* tableValues = new QPushButton(tr("Reset the other modes"));
    tableValues->setObjectName("resetRadarModes");
    tableValues->setToolTip(tr("The other rows back to the radar-mode file's values (no radarModes in the request)"));
    connect(tableValues, &QPushButton::clicked, this, [this] {
        core::SnapshotRequest c = request();
        c.radarModes.clear();
        commit(c);
    });
    row->addWidget(tableValues);
    row->addStretch(1);
    v->addLayout(row);
    // The seed on a line of its own: beside the buttons the page would not fit beside the preview.
    row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Seed")));
    seed_ = new QSpinBox;
    seed_->setObjectName("seed");
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setKeyboardTracking(false);
    connect(seed_, &QSpinBox::valueChanged, this, [this](int s) {
        core::SnapshotRequest c = request();
        c.seed = static_cast<std::uint64_t>(s);
        commit(c);
    });
    row->addWidget(seed_);
    row->addStretch(1);
    v->addLayout(row);
    v->addWidget(note(tr("Noise added (last snapshot) against the Rayleigh density")));
    histogram_ = new ui::NoiseHistogram;
    histogram_->setMinimumHeight(150);
    v->addWidget(histogram_, 1);
}

void NoisePage::sync()
{
    WorkbenchPage::sync();
    const core::SnapshotRequest& r = request();
    {
        QSignalBlocker b(seed_);
        seed_->setValue(static_cast<int>(std::min<std::uint64_t>(r.seed, static_cast<std::uint64_t>(std::numeric_limits<int>::max()))));
    }
    modes_->sync();
    view_->resizeColumnsToContents();
    if (const int current = modes_->currentRow(); current >= 0) view_->selectRow(current);
    modeValues_->setEnabled(!model()->sigmaFromMode() || !model()->thresholdFromMode());
}

void NoisePage::showSnapshot(const std::shared_ptr<const core::Snapshot>& snapshot)
{
    if (snapshot) histogram_->setNoise(snapshot->prenoise, snapshot->noisy, snapshot->noiseThreshold, snapshot->sigma);
    else histogram_->setNoise({}, {}, 0, 0);
}

} // namespace sarsnap::app
