#include "panels/CorrelationPanel.h"
#include "BackgroundJobs.h"

#include "FieldEditors.h"
#include "Labels.h"
#include "LinkedViews.h"
#include "RequestModel.h"
#include "sensors/IrView.h"
#include "sensors/SensorPipeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace sarsnap::app {

namespace {

QImage greyImage(const cv::Mat& m)
{
    QImage im(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_Grayscale8);
    return im.copy();
}

QImage bgrImage(const cv::Mat& m)
{
    QImage im(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_BGR888);
    return im.copy();
}

} // namespace

CorrelationPanel::CorrelationPanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    setObjectName("correlationPanel");
    views_ = new ui::LinkedViews(this);
    views_->setObjectName("linkedViews");
    views_->setImages({QImage(), QImage(), QImage()}, {tr("SAR"), tr("Visual"), tr("IR")});

    time_ = new QSlider(Qt::Horizontal, this);
    time_->setObjectName("timeOfDay");
    time_->setRange(0, 24 * 6 - 1); // ten-minute steps
    time_->setValue(14 * 6);
    time_->setToolTip(tr("Local mean solar time of the patch; visual and IR follow, the radar does not change"));
    timeLabel_ = new QLabel(this);
    timeLabel_->setMinimumWidth(110);
    band_ = new QComboBox(this);
    band_->setObjectName("band");
    band_->addItem(tr("LWIR 8-12 um"), "lwir");
    band_->addItem(tr("MWIR 3-5 um"), "mwir");
    palette_ = new QComboBox(this);
    palette_->setObjectName("palette");
    palette_->addItem(tr("White hot"));
    palette_->addItem(tr("Black hot"));
    level_ = new QDoubleSpinBox(this);
    level_->setObjectName("irLevel");
    level_->setRange(0, 200);
    level_->setDecimals(2);
    level_->setSingleStep(0.5);
    level_->setToolTip(tr("Band radiance shown mid-grey, W/(m2 sr)"));
    gain_ = new QDoubleSpinBox(this);
    gain_->setObjectName("irGain");
    gain_->setRange(0.1, 10000);
    gain_->setDecimals(1);
    gain_->setToolTip(tr("Grey levels per W/(m2 sr)"));
    autoGain_ = new QCheckBox(tr("Auto gain"), this);
    autoGain_->setObjectName("autoGain");
    autoGain_->setChecked(true);
    mode_ = new QComboBox(this);
    mode_->setObjectName("viewMode");
    mix_ = new QSlider(Qt::Horizontal, this);
    mix_->setObjectName("mix");
    mix_->setRange(0, 100);
    mix_->setValue(50);
    mix_->setToolTip(tr("Swipe position or blend weight"));
    fillModes({0, 1, 2});
    readout_ = new QLabel(this);
    readout_->setObjectName("correlationReadout");
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setMinimumHeight(2 * fontMetrics().height() + 6);
    readout_->setWordWrap(true);
    status_ = new QLabel(this);
    status_->setObjectName("correlationStatus");

    auto* row1 = new QHBoxLayout;
    auto* timeTitle = new QLabel(tr("Time of day"), this);
    auto* bandTitle = new QLabel(tr("Band"), this);
    row1->addWidget(timeTitle);
    row1->addWidget(time_, 1);
    row1->addWidget(timeLabel_);
    row1->addSpacing(12);
    row1->addWidget(new QLabel(tr("View"), this));
    row1->addWidget(mode_);
    row1->addWidget(mix_);
    auto* row2 = new QHBoxLayout;
    row2->addWidget(bandTitle);
    row2->addWidget(band_);
    row2->addWidget(palette_);
    row2->addSpacing(12);
    row2->addWidget(autoGain_);
    row2->addWidget(new QLabel(tr("Level"), this));
    row2->addWidget(level_);
    row2->addWidget(new QLabel(tr("Gain"), this));
    row2->addWidget(gain_);
    row2->addStretch(1);
    // The weather the visual and IR views see; an edit re-computes them (the radar does not change).
    weather_ = std::make_unique<FieldEditors>(model_, [this](const core::SnapshotRequest& c) {
        if (!model_->setRequest(c)) return false; // refused: the model says why
        if (isVisible()) compute();
        return true;
    });
    auto* row3 = new QHBoxLayout;
    const std::pair<const char*, QString> weather[] = {{"environment.airTempC", tr("Air")},
                                                       {"environment.airSwingK", tr("daily swing")},
                                                       {"environment.humidityPct", tr("humidity")},
                                                       {"environment.windMs", tr("wind")},
                                                       {"environment.cloud", tr("cloud")}};
    for (const auto& [path, title] : weather) {
        auto* label = new QLabel(title, this);
        QWidget* editor = weather_->number(path);
        editor->setParent(this);
        row3->addWidget(label);
        row3->addWidget(editor);
    }
    row3->addStretch(1);
    weather_->sync();
    connect(model_, &RequestModel::changed, this, [this] { weather_->sync(); });
    auto* controls = new QVBoxLayout;
    controls->addLayout(row1);
    controls->addLayout(row2);
    controls->addLayout(row3);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(views_, 1);
    lay->addLayout(controls);
    lay->addWidget(readout_);
    lay->addWidget(status_);

    watcher_ = new QFutureWatcher<Computed>(this);
    connect(watcher_, &QFutureWatcherBase::finished, this, &CorrelationPanel::onComputed);
    connect(time_, &QSlider::valueChanged, this, [this] {
        timeLabel_->setText(
            tr("%1 local").arg(QString("%1:%2").arg(minutesOfDay() / 60, 2, 10, QChar('0')).arg(minutesOfDay() % 60, 2, 10, QChar('0'))));
        compute();
    });
    timeLabel_->setText(tr("%1 local").arg("14:00"));
    connect(band_, &QComboBox::currentIndexChanged, this, &CorrelationPanel::compute);
    connect(palette_, &QComboBox::currentIndexChanged, this, &CorrelationPanel::refreshIr);
    connect(autoGain_, &QCheckBox::toggled, this, [this](bool on) {
        level_->setEnabled(!on);
        gain_->setEnabled(!on);
        refreshIr();
    });
    level_->setEnabled(false);
    gain_->setEnabled(false);
    connect(level_, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!autoGain_->isChecked()) refreshIr();
    });
    connect(gain_, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!autoGain_->isChecked()) refreshIr();
    });
    connect(mode_, &QComboBox::currentIndexChanged, this, &CorrelationPanel::applyMode);
    connect(mix_, &QSlider::valueChanged, this, [this](int v) { views_->setMix(v / 100.0); });
    connect(views_, &ui::LinkedViews::cursorMoved, this, &CorrelationPanel::updateReadout);
}

namespace {

// One entry of the view-mode box: a mode and the views it shows (a = single view or top of a pair).
struct ViewModeEntry {
    const char* label;
    ui::LinkedViews::Mode mode;
    int a, b;
};

const ViewModeEntry kViewModes[] = {
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Side by side"), ui::LinkedViews::Mode::SideBySide, -1, -1},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Single: SAR"), ui::LinkedViews::Mode::Single, 0, -1},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Single: visual"), ui::LinkedViews::Mode::Single, 1, -1},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Single: IR"), ui::LinkedViews::Mode::Single, 2, -1},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Swipe visual | IR"), ui::LinkedViews::Mode::Swipe, 1, 2},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Swipe SAR | visual"), ui::LinkedViews::Mode::Swipe, 0, 1},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Swipe SAR | IR"), ui::LinkedViews::Mode::Swipe, 0, 2},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Blend visual over IR"), ui::LinkedViews::Mode::Blend, 1, 2},
    {QT_TRANSLATE_NOOP("sarsnap::app::CorrelationPanel", "Blend SAR over visual"), ui::LinkedViews::Mode::Blend, 0, 1},
};

} // namespace

void CorrelationPanel::fillModes(const std::vector<int>& allowed)
{
    auto has = [&](int i) { return i < 0 || std::find(allowed.begin(), allowed.end(), i) != allowed.end(); };
    const QSignalBlocker block(mode_);
    mode_->clear();
    for (int i = 0; i < static_cast<int>(std::size(kViewModes)); ++i) {
        const ViewModeEntry& e = kViewModes[i];
        if (e.mode == ui::LinkedViews::Mode::SideBySide && allowed.size() < 2) continue;
        if (has(e.a) && has(e.b)) mode_->addItem(tr(e.label), i);
    }
    mode_->setCurrentIndex(0);
    applyMode();
}

void CorrelationPanel::applyMode()
{
    const int i = mode_->currentData().toInt();
    if (i < 0 || i >= static_cast<int>(std::size(kViewModes))) return;
    const ViewModeEntry& e = kViewModes[i];
    if (e.mode == ui::LinkedViews::Mode::Single) views_->setSingle(e.a);
    else if (e.mode != ui::LinkedViews::Mode::SideBySide) views_->setPair(e.a, e.b);
    views_->setMode(e.mode);
    mix_->setEnabled(e.b >= 0);
}

void CorrelationPanel::setComputeWhileHidden(bool on)
{
    computeWhileHidden_ = on;
    if (on && snap_ && (!current_ || current_->planView != snap_->planView)) compute();
}

CorrelationPanel::~CorrelationPanel() { watcher_->waitForFinished(); }

int CorrelationPanel::minutesOfDay() const { return time_->value() * 10; }

void CorrelationPanel::setMinutesOfDay(int minutes) { time_->setValue(std::clamp(minutes / 10, 0, time_->maximum())); }

core::Environment CorrelationPanel::environment() const
{
    core::Environment env = model_->request().environment;
    const std::string date = env.time.size() >= 10 ? env.time.substr(0, 10) : "2026-06-21";
    env.time =
        date + QString("T%1:%2").arg(minutesOfDay() / 60, 2, 10, QChar('0')).arg(minutesOfDay() % 60, 2, 10, QChar('0')).toStdString();
    env.band = band_->currentData().toString() == "mwir" ? core::IrBand::Mwir : core::IrBand::Lwir;
    return env;
}

void CorrelationPanel::showSnapshot(std::shared_ptr<const core::Snapshot> snap)
{
    snap_ = std::move(snap);
    if (!snap_) return;
    const QImage sar = greyImage(snap_->displayed());
    if (current_ && current_->planView == snap_->planView) views_->setImage(0, sar); // same ground: visual and IR stay
    else views_->setImages({sar, QImage(), QImage()}, {tr("SAR"), tr("Visual"), tr("IR")});
    if (isVisible() || computeWhileHidden_) compute();
}

void CorrelationPanel::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    if (snap_ && (!current_ || current_->planView != snap_->planView)) compute();
}

void CorrelationPanel::compute()
{
    if (!snap_ || !model_->scene()) return;
    if (watcher_->isRunning()) {
        again_ = true;
        return;
    }
    again_ = false;
    if (pipelineScene_ != model_->scene()) {
        try {
            pipeline_ = std::make_shared<core::SensorPipeline>(model_->scene());
            pipelineScene_ = model_->scene();
        } catch (const std::exception& e) {
            status_->setText(tr("Visual and IR unavailable: %1").arg(QString::fromStdString(e.what())));
            return;
        }
    }
    // Immutable inputs by value; the pipeline is used by one job at a time.
    auto pipe = pipeline_;
    auto snap = snap_;
    const core::Environment env = environment();
    status_->setText(tr("Computing visual and IR for %1 ...").arg(QString::fromStdString(env.time)));
    watcher_->setFuture(runInBackground([pipe, snap, env]() -> Computed {
        try {
            return {std::make_shared<core::SensorViews>(
                        pipe->run(snap->geometry, snap->planView, env, core::SensorSet{true, true, true}, snap->request.params.shadow)),
                    {}};
        } catch (const std::exception& e) {
            return {nullptr, QString::fromStdString(e.what())};
        }
    }));
}

void CorrelationPanel::onComputed()
{
    const Computed result = watcher_->result();
    auto v = result.views;
    if (again_) { compute(); }
    if (!v || v->visual.empty()) {
        status_->setText(tr("Visual and IR failed: %1").arg(result.error));
        return;
    }
    if (!snap_ || v->planView != snap_->planView) return; // made for an earlier snapshot
    current_ = v;
    const QImage visual = bgrImage(v->visual);
    views_->setImage(1, visual);
    refreshIr();
    double tables = 0;
    for (const auto& t : v->timings)
        if (t.stage == "thermalTables" && !t.cached) tables = t.ms;
    status_->setText(
        tr("Sun azimuth %1, elevation %2 deg; visual + IR in %3 ms%4")
            .arg(Labels::num(v->sun.position.azimuthDeg, 1), Labels::num(v->sun.position.elevationDeg, 1), Labels::num(v->totalMs, 0),
                 tables > 0 ? tr(" (thermal tables built in %1 ms)").arg(Labels::num(tables, 0)) : tr(" (thermal tables reused)")));
    if (views_->hasCursor()) updateReadout(views_->cursorPoint());
    emit viewsUpdated();
}

void CorrelationPanel::refreshIr()
{
    if (!current_ || current_->radiance.empty()) return;
    double level = level_->value(), gain = gain_->value();
    if (autoGain_->isChecked()) {
        core::autoLevelGain(current_->radiance, level, gain);
        const QSignalBlocker b1(level_), b2(gain_);
        level_->setValue(level);
        gain_->setValue(gain);
    }
    const auto pal = palette_->currentIndex() == 1 ? core::IrPalette::BlackHot : core::IrPalette::WhiteHot;
    views_->setImage(2, greyImage(core::irDisplay(current_->radiance, pal, level, gain)));
}

void CorrelationPanel::updateReadout(QPointF p)
{
    if (!snap_) return;
    const int N = snap_->geometry->grid();
    const int c = static_cast<int>(std::floor(p.x())), r = static_cast<int>(std::floor(p.y()));
    if (r < 0 || c < 0 || r >= N || c >= N) return;
    const core::LatLon ll = snap_->geometry->pixelToLatLon(p.y(), p.x());
    const core::PlanView& pv = *snap_->planView;
    QString text =
        tr("row %1 col %2  lat %3 lon %4  elevation %5 m  height %6 m  material %7  SAR %8")
            .arg(r)
            .arg(c)
            .arg(Labels::num(ll.latDeg, 6), Labels::num(ll.lonDeg, 6), Labels::num(pv.elevation.at<float>(r, c), 1),
                 Labels::num(pv.height.at<float>(r, c), 1))
            .arg(model_->scene() ? QString::fromStdString(model_->scene()->materials().material(pv.material.at<std::uint16_t>(r, c)).name)
                                 : QString())
            .arg(snap_->displayed().at<std::uint8_t>(r, c));
    if (current_ && current_->planView == snap_->planView && !current_->visual.empty()) {
        const cv::Vec3b bgr = current_->visual.at<cv::Vec3b>(r, c);
        text += tr("\nvisual RGB %1,%2,%3  %4  IR %5 K (%6 C)  radiance %7 W/(m2 sr)")
                    .arg(bgr[2])
                    .arg(bgr[1])
                    .arg(bgr[0])
                    .arg(current_->sunLit.at<std::uint8_t>(r, c) ? tr("sunlit") : tr("sun shadow"))
                    .arg(Labels::num(current_->surfaceK.at<float>(r, c), 2), Labels::num(current_->surfaceK.at<float>(r, c) - 273.15, 1),
                         Labels::num(current_->radiance.at<float>(r, c), 3));
    }
    readout_->setText(text);
}

} // namespace sarsnap::app
