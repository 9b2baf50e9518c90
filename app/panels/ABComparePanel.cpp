#include "panels/ABComparePanel.h"

#include "BackgroundJobs.h"
#include "GainHistogram.h"
#include "LinkedViews.h"
#include "RequestModel.h"
#include "sar/SnapshotPipeline.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace sarsnap::app {

namespace {

QImage grey(const cv::Mat& m) { return QImage(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_Grayscale8).copy(); }

QImage bgr(const cv::Mat& m)
{
    cv::Mat rgb;
    cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
    return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
}

QString pct(double f) { return std::isfinite(f) ? QString::number(100 * f, 'f', 2) + " %" : QStringLiteral("–"); }

} // namespace

ABComparePanel::ABComparePanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    a_ = core::builtInPreset("defaults");
    b_ = core::builtInPreset("report 1989");
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(4, 4, 4, 4);
    auto* top = new QGridLayout;
    aSource_ = new QComboBox;
    bSource_ = new QComboBox;
    aSource_->setObjectName("abSourceA");
    bSource_->setObjectName("abSourceB");
    fillSources();
    aLabel_ = new QLabel;
    bLabel_ = new QLabel;
    auto* takeA = new QPushButton(tr("A ← current request"));
    auto* takeB = new QPushButton(tr("B ← current request"));
    connect(takeA, &QPushButton::clicked, this, &ABComparePanel::takeCurrentAsA);
    connect(takeB, &QPushButton::clicked, this, &ABComparePanel::takeCurrentAsB);
    connect(aSource_, &QComboBox::activated, this, [this](int i) {
        if (i > 0) setA(core::builtInPreset(aSource_->itemData(i).toString().toStdString()));
    });
    connect(bSource_, &QComboBox::activated, this, [this](int i) {
        if (i > 0) setB(core::builtInPreset(bSource_->itemData(i).toString().toStdString()));
    });
    top->addWidget(new QLabel(tr("<b>A</b>")), 0, 0);
    top->addWidget(aSource_, 0, 1);
    top->addWidget(takeA, 0, 2);
    top->addWidget(aLabel_, 0, 3);
    top->addWidget(new QLabel(tr("<b>B</b>")), 1, 0);
    top->addWidget(bSource_, 1, 1);
    top->addWidget(takeB, 1, 2);
    top->addWidget(bLabel_, 1, 3);
    top->setColumnStretch(3, 1);
    compare_ = new QPushButton(tr("Compare"));
    compare_->setObjectName("abCompare");
    compare_->setToolTip(tr("Run A and B on the current patch, mode and seed"));
    connect(compare_, &QPushButton::clicked, this, &ABComparePanel::compare);
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->setObjectName("abCancel");
    cancel_->setEnabled(false);
    connect(cancel_, &QPushButton::clicked, this, &ABComparePanel::cancel);
    viewCombo_ = new QComboBox;
    viewCombo_->addItems({tr("side by side"), tr("flip (F)"), tr("difference B − A")});
    connect(viewCombo_, &QComboBox::activated, this, [this](int i) { setView(static_cast<View>(i)); });
    top->addWidget(compare_, 0, 4);
    top->addWidget(cancel_, 0, 5);
    top->addWidget(viewCombo_, 1, 4, 1, 2);
    v->addLayout(top);
    status_ = new QLabel(tr("Choose A and B, then Compare."));
    status_->setWordWrap(true);
    v->addWidget(status_);

    auto* split = new QSplitter(Qt::Vertical);
    views_ = new ui::LinkedViews;
    split->addWidget(views_);
    auto* bottom = new QWidget;
    auto* bl = new QHBoxLayout(bottom);
    bl->setContentsMargins(0, 0, 0, 0);
    changedTable_ = new QTableWidget(0, 3);
    changedTable_->setObjectName("abChanged");
    changedTable_->setHorizontalHeaderLabels({tr("changed parameter"), tr("A"), tr("B")});
    changedTable_->horizontalHeader()->setStretchLastSection(true);
    changedTable_->verticalHeader()->setVisible(false);
    changedTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    bl->addWidget(changedTable_, 3);
    statsTable_ = new QTableWidget(7, 2);
    statsTable_->setObjectName("abStats");
    statsTable_->setHorizontalHeaderLabels({tr("A"), tr("B")});
    statsTable_->setVerticalHeaderLabels(
        {tr("mean"), tr("std"), tr("in shadow"), tr("saturated"), tr("RMSE B − A"), tr("max |B − A|"), tr("pixels changed")});
    statsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    statsTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    bl->addWidget(statsTable_, 2);
    auto* hists = new QVBoxLayout;
    histA_ = new ui::GainHistogram;
    histB_ = new ui::GainHistogram;
    histA_->setToolTip(tr("Histogram of A (grey levels 0..255)"));
    histB_->setToolTip(tr("Histogram of B (grey levels 0..255)"));
    hists->addWidget(new QLabel(tr("Histogram A")));
    hists->addWidget(histA_, 1);
    hists->addWidget(new QLabel(tr("Histogram B")));
    hists->addWidget(histB_, 1);
    bl->addLayout(hists, 2);
    bottom->setMinimumHeight(240);
    split->addWidget(bottom);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);
    v->addWidget(split, 1);

    auto* f = new QShortcut(
        QKeySequence(Qt::Key_F), this, [this] { flip(); }, Qt::WidgetWithChildrenShortcut);
    f->setObjectName("abFlipKey");
    setA(a_);
    setB(b_);
}

ABComparePanel::~ABComparePanel() { watcher_.waitForFinished(); }

void ABComparePanel::fillSources()
{
    for (QComboBox* c : {aSource_, bSource_}) {
        c->clear();
        c->addItem(tr("preset…"));
        for (const core::EffectPreset& p : core::builtInPresets())
            c->addItem(QString::fromStdString(p.name), QString::fromStdString(p.name));
    }
}

void ABComparePanel::setA(const core::EffectPreset& p)
{
    a_ = p;
    aLabel_->setText(QString::fromStdString(p.name));
    changed_ = core::parameterDifferences(a_.params, b_.params);
}

void ABComparePanel::setB(const core::EffectPreset& p)
{
    b_ = p;
    bLabel_->setText(QString::fromStdString(p.name));
    changed_ = core::parameterDifferences(a_.params, b_.params);
}

void ABComparePanel::takeCurrentAsA()
{
    const auto& r = model_->request();
    setA(core::presetFromRequest(r, r.preset.empty() ? tr("current request").toStdString() : r.preset));
}

void ABComparePanel::takeCurrentAsB()
{
    const auto& r = model_->request();
    setB(core::presetFromRequest(r, r.preset.empty() ? tr("current request").toStdString() : r.preset));
}

bool ABComparePanel::compare()
{
    const auto scene = model_->scene();
    if (!scene || running()) return false;
    // Same patch, mode, seed and gain: only the effect sections differ.
    core::SnapshotRequest ra = model_->request(), rb = model_->request();
    core::applyPreset(a_, ra);
    core::applyPreset(b_, rb);
    compare_->setEnabled(false);
    cancel_->setEnabled(true);
    status_->setText(tr("Running A and B…"));
    progress_ = std::make_shared<AtomicProgress>();
    watcher_.setFuture(runInBackground([scene, ra, rb, progress = progress_] {
        Outcome o;
        try {
            core::SnapshotPipeline pipe(scene);
            o.a = std::make_shared<const core::Snapshot>(pipe.run(ra, progress.get()));
            o.b = std::make_shared<const core::Snapshot>(pipe.run(rb, progress.get()));
        } catch (const core::Cancelled&) {
            o.error = tr("cancelled");
        } catch (const std::exception& e) {
            o.error = QString::fromStdString(e.what());
        }
        return o;
    }));
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &ABComparePanel::onDone, Qt::UniqueConnection);
    return true;
}

void ABComparePanel::cancel()
{
    if (running() && progress_) progress_->cancel = true;
}

void ABComparePanel::onDone()
{
    compare_->setEnabled(true);
    cancel_->setEnabled(false);
    const Outcome o = watcher_.result();
    if (!o.error.isEmpty()) {
        status_->setText(tr("Not compared: %1").arg(o.error));
        emit compared(false);
        return;
    }
    snapA_ = o.a;
    snapB_ = o.b;
    const cv::Mat ia = snapA_->displayed(), ib = snapB_->displayed();
    statsA_ = core::snapshotStats(*snapA_);
    statsB_ = core::snapshotStats(*snapB_);
    diff_ = core::imageDifference(ia, ib);
    changed_ = core::parameterDifferences(a_.params, b_.params);
    imageA_ = grey(ia);
    imageB_ = grey(ib);
    diffImage_ = bgr(core::differenceImage(ia, ib));
    histA_->setImage(ia);
    histB_->setImage(ib);
    changedTable_->setRowCount(0);
    for (const core::ParamDifference& d : changed_) {
        const int r = changedTable_->rowCount();
        changedTable_->insertRow(r);
        changedTable_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(d.field)));
        changedTable_->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(d.valueA)));
        changedTable_->setItem(r, 2, new QTableWidgetItem(QString::fromStdString(d.valueB)));
    }
    changedTable_->resizeColumnToContents(0);
    const QStringList a{QString::number(statsA_.mean, 'f', 2), QString::number(statsA_.stdDev, 'f', 2), pct(statsA_.shadowFraction),
                        pct(statsA_.saturatedFraction)};
    const QStringList b{QString::number(statsB_.mean, 'f', 2), QString::number(statsB_.stdDev, 'f', 2), pct(statsB_.shadowFraction),
                        pct(statsB_.saturatedFraction)};
    for (int r = 0; r < 4; ++r) {
        statsTable_->setItem(r, 0, new QTableWidgetItem(a[r]));
        statsTable_->setItem(r, 1, new QTableWidgetItem(b[r]));
    }
    const QStringList d{QString::number(diff_.rmse, 'f', 3), QString::number(diff_.maxAbs, 'f', 0), pct(diff_.changedFraction)};
    for (int r = 0; r < 3; ++r) {
        statsTable_->setSpan(4 + r, 0, 1, 2);
        statsTable_->setItem(4 + r, 0, new QTableWidgetItem(d[r]));
    }
    status_->setText(tr("A: %1 · params %2    B: %3 · params %4    %n parameter(s) differ; RMSE %5 grey levels", nullptr,
                        static_cast<int>(changed_.size()))
                         .arg(QString::fromStdString(a_.name), QString::fromStdString(core::snapshotParamsHash(*snapA_)),
                              QString::fromStdString(b_.name), QString::fromStdString(core::snapshotParamsHash(*snapB_)))
                         .arg(diff_.rmse, 0, 'f', 3));
    showImages();
    emit compared(true);
}

void ABComparePanel::showImages()
{
    if (imageA_.isNull()) return;
    views_->setImages({imageA_, imageB_, diffImage_},
                      {tr("A: %1").arg(QString::fromStdString(a_.name)), tr("B: %1").arg(QString::fromStdString(b_.name)),
                       tr("B − A (red brighter, blue darker; ±%1)").arg(std::max(1.0, diff_.maxAbs), 0, 'f', 0)});
    switch (view_) {
    case View::SideBySide: views_->setMode(ui::LinkedViews::Mode::SideBySide); break;
    case View::Flip: views_->setMode(ui::LinkedViews::Mode::Single); break;
    case View::Difference:
        views_->setMode(ui::LinkedViews::Mode::Single);
        views_->setSingle(2);
        break;
    }
}

void ABComparePanel::setView(View v)
{
    view_ = v;
    viewCombo_->setCurrentIndex(static_cast<int>(v));
    if (v == View::Flip && views_->single() > 1) views_->setSingle(0);
    showImages();
}

void ABComparePanel::flip()
{
    if (view_ != View::Flip) {
        setView(View::Flip);
        views_->setSingle(0);
        return;
    }
    views_->setSingle(views_->single() == 0 ? 1 : 0);
}

int ABComparePanel::flipped() const { return views_->single(); }

} // namespace sarsnap::app
