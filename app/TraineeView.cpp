#include "TraineeView.h"

#include "ExerciseController.h"
#include "GainHistogram.h"
#include "InstructorPin.h"
#include "LinkedViews.h"
#include "panels/SarPanel.h"
#include "panels/TrialAnswerView.h"
#include "patch/PatchGeometry.h"
#include "sar/Gain.h"
#include "sar/RequestValidation.h"
#include "SarView.h"
#include "sensors/IrView.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sarsnap::app {

namespace {

QImage greyImage(const cv::Mat& m)
{
    if (m.empty()) return {};
    return QImage(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_Grayscale8).copy();
}

QImage bgrImage(const cv::Mat& m)
{
    if (m.empty()) return {};
    return QImage(m.data, m.cols, m.rows, static_cast<int>(m.step), QImage::Format_BGR888).copy();
}

QString signedGain(int g) { return g > 0 ? QString("+%1").arg(g) : (g < 0 ? QString(QChar(0x2212)) + QString::number(-g) : QString("0")); }

const char* const kSensorNames[] = {QT_TRANSLATE_NOOP("sarsnap::app::TraineeView", "SAR"),
                                    QT_TRANSLATE_NOOP("sarsnap::app::TraineeView", "Visual"),
                                    QT_TRANSLATE_NOOP("sarsnap::app::TraineeView", "IR")};

/// A view-mode entry: the mode and its views (a alone, or a over b).
struct ModeEntry {
    ui::LinkedViews::Mode mode;
    int a = -1, b = -1;
};

} // namespace

TraineeView::TraineeView(ExerciseController* exercise, QWidget* parent) : QWidget(parent, Qt::Window), exercise_(exercise)
{
    setObjectName("traineeView");
    setWindowTitle(tr("sarsnap — trainee display"));
    setAttribute(Qt::WA_DeleteOnClose, false);

    pages_ = new QStackedWidget(this);
    sensorPage_ = new QWidget(pages_);
    sensorPage_->setObjectName("traineeSensors");
    auto* col = new QVBoxLayout(sensorPage_);
    col->setContentsMargins(6, 6, 6, 6);
    sar_ = new ui::SarView(sensorPage_);
    sar_->setObjectName("traineeSar");
    sar_->setShowTrueBearing(false); // the absolute bearing would give the geometry away
    sar_->setPlaceholder(tr("Waiting for the instructor's snapshot"));
    linked_ = new ui::LinkedViews(sensorPage_);
    linked_->setObjectName("traineeLinkedViews");
    linked_->setImages({QImage(), QImage(), QImage()}, {tr(kSensorNames[0]), tr(kSensorNames[1]), tr(kSensorNames[2])});
    col->addWidget(sar_, 1);
    col->addWidget(linked_, 1);

    // The SAR's display controls: receiver gain (right = brighter) and contrast (the LUT's slope).
    sarRow_ = new QWidget(sensorPage_);
    sarRow_->setObjectName("traineeSarControls");
    auto* sr = new QHBoxLayout(sarRow_);
    sr->setContentsMargins(0, 0, 0, 0);
    const core::RequestField& ir = core::requestField("params.gain.intercept");
    sarGain_ = new QSlider(Qt::Horizontal, sarRow_);
    sarGain_->setObjectName("traineeSarGain");
    sarGain_->setRange(SarPanel::positionForGain(static_cast<int>(-ir.max)), SarPanel::positionForGain(static_cast<int>(-ir.min)));
    sarGain_->setPageStep(8);
    sarGain_->setMinimumWidth(sarGain_->maximum() - sarGain_->minimum() + 16);
    sarGain_->setToolTip(tr("Receiver gain: right is brighter"));
    sarGainValue_ = new QLabel(sarRow_);
    sarGainValue_->setMinimumWidth(sarGainValue_->fontMetrics().horizontalAdvance("+255") + 6);
    sarGainValue_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    const core::RequestField& slr = core::requestField("params.gain.slope");
    contrast_ = new QDoubleSpinBox(sarRow_);
    contrast_->setObjectName("traineeSarContrast");
    contrast_->setRange(slr.min, slr.max);
    contrast_->setDecimals(2);
    contrast_->setSingleStep(0.1);
    contrast_->setValue(1.0);
    contrast_->setToolTip(tr("Contrast: displayed levels per input level"));
    sarReset_ = new QPushButton(tr("Reset"), sarRow_);
    histogram_ = new ui::GainHistogram(sarRow_);
    histogram_->setFixedSize(220, 64);
    sr->addWidget(new QLabel(tr("SAR gain"), sarRow_));
    sr->addWidget(sarGain_, 2);
    sr->addWidget(sarGainValue_);
    sr->addSpacing(12);
    sr->addWidget(new QLabel(tr("Contrast"), sarRow_));
    sr->addWidget(contrast_);
    sr->addWidget(sarReset_);
    sr->addWidget(histogram_);
    sr->addStretch(1);
    col->addWidget(sarRow_);

    // The IR's display controls: palette, level and gain (or automatic).
    irRow_ = new QWidget(sensorPage_);
    irRow_->setObjectName("traineeIrControls");
    auto* irl = new QHBoxLayout(irRow_);
    irl->setContentsMargins(0, 0, 0, 0);
    palette_ = new QComboBox(irRow_);
    palette_->setObjectName("traineePalette");
    palette_->addItem(tr("White hot"));
    palette_->addItem(tr("Black hot"));
    autoGain_ = new QCheckBox(tr("Auto gain"), irRow_);
    autoGain_->setChecked(true);
    irLevel_ = new QDoubleSpinBox(irRow_);
    irLevel_->setRange(0, 200);
    irLevel_->setDecimals(2);
    irLevel_->setSingleStep(0.5);
    irLevel_->setEnabled(false);
    irGain_ = new QDoubleSpinBox(irRow_);
    irGain_->setRange(0.1, 10000);
    irGain_->setDecimals(1);
    irGain_->setEnabled(false);
    irl->addWidget(new QLabel(tr("IR"), irRow_));
    irl->addWidget(palette_);
    irl->addSpacing(12);
    irl->addWidget(autoGain_);
    irl->addWidget(new QLabel(tr("Level"), irRow_));
    irl->addWidget(irLevel_);
    irl->addWidget(new QLabel(tr("Gain"), irRow_));
    irl->addWidget(irGain_);
    irl->addStretch(1);
    col->addWidget(irRow_);

    // How several sensors share the screen.
    viewRow_ = new QWidget(sensorPage_);
    auto* vr = new QHBoxLayout(viewRow_);
    vr->setContentsMargins(0, 0, 0, 0);
    mode_ = new QComboBox(viewRow_);
    mode_->setObjectName("traineeViewMode");
    mix_ = new QSlider(Qt::Horizontal, viewRow_);
    mix_->setRange(0, 100);
    mix_->setValue(50);
    mix_->setToolTip(tr("Swipe position or blend weight"));
    vr->addWidget(new QLabel(tr("View"), viewRow_));
    vr->addWidget(mode_);
    mix_->setMaximumWidth(360);
    vr->addWidget(mix_, 1);
    vr->addStretch(2);
    col->addWidget(viewRow_);

    // Range and azimuth under the cursor: what the aircraft's display would give, no layer values.
    readout_ = new QLabel(sensorPage_);
    readout_->setObjectName("traineeReadout");
    readout_->setFixedHeight(readout_->fontMetrics().lineSpacing() + 4);
    col->addWidget(readout_);

    trial_ = new TrialAnswerView(exercise_, pages_);
    trial_->setObjectName("traineeTrial");
    trial_->setForTrainee(true);
    trial_->layout()->setContentsMargins(6, 6, 6, 6); // the Exercise tab embeds it flush; a screen of its own does not
    pages_->addWidget(sensorPage_);
    pages_->addWidget(trial_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    lay->addWidget(pages_);

    connect(sarGain_, &QSlider::valueChanged, this, [this](int pos) {
        gain_ = SarPanel::gainAtPosition(pos);
        sarGainChanged();
    });
    connect(contrast_, &QDoubleSpinBox::valueChanged, this, &TraineeView::sarGainChanged);
    connect(sarReset_, &QPushButton::clicked, this, [this] { setSarGain(1.0, 0.0); });
    connect(palette_, &QComboBox::currentIndexChanged, this, &TraineeView::refreshImages);
    connect(autoGain_, &QCheckBox::toggled, this, [this](bool on) {
        irLevel_->setEnabled(!on);
        irGain_->setEnabled(!on);
        refreshImages();
    });
    connect(irLevel_, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!autoGain_->isChecked()) refreshImages();
    });
    connect(irGain_, &QDoubleSpinBox::valueChanged, this, [this] {
        if (!autoGain_->isChecked()) refreshImages();
    });
    connect(mode_, &QComboBox::currentIndexChanged, this, &TraineeView::applyMode);
    connect(mix_, &QSlider::valueChanged, this, [this](int v) { linked_->setMix(v / 100.0); });
    connect(sar_, &ui::SarView::cursorOverPixel, this, [this](int row, int col) {
        if (row < 0 || col < 0) readout_->clear();
        else showRangeAzimuth(QPointF(col + 0.5, row + 0.5));
    });
    connect(linked_, &ui::LinkedViews::cursorMoved, this, &TraineeView::showRangeAzimuth);
    connect(exercise_, &ExerciseController::trialFinished, this, [this] { finished_ = true; });

    // The only key of its own: F11, the instructor's way out (the PIN first).
    auto* leave = new QShortcut(QKeySequence(Qt::Key_F11), this, this, &TraineeView::askToLeave);
    leave->setContext(Qt::WindowShortcut);

    setSensors({0});
    sarGainChanged();
    resize(1280, 900);
}

TraineeView::~TraineeView() = default;

void TraineeView::setSensors(const std::vector<int>& allowed)
{
    sensors_.clear();
    for (int i : {0, 1, 2})
        if (std::find(allowed.begin(), allowed.end(), i) != allowed.end()) sensors_.push_back(i);
    if (sensors_.empty()) sensors_ = {0};
    const bool sarOnly = sensors_ == std::vector<int>{0};
    const auto has = [this](int i) { return std::find(sensors_.begin(), sensors_.end(), i) != sensors_.end(); };
    sar_->setVisible(sarOnly);
    linked_->setVisible(!sarOnly);
    linked_->setShown(sensors_);
    sarRow_->setVisible(has(0));
    irRow_->setVisible(has(2));
    viewRow_->setVisible(sensors_.size() > 1);
    fillModes();
    refreshImages();
}

void TraineeView::fillModes()
{
    const QSignalBlocker block(mode_);
    mode_->clear();
    const auto name = [](int i) { return tr(kSensorNames[i]); };
    auto add = [this](const QString& label, ModeEntry e) { mode_->addItem(label, QVariantList{static_cast<int>(e.mode), e.a, e.b}); };
    if (sensors_.size() > 1) add(tr("Side by side"), {ui::LinkedViews::Mode::SideBySide});
    for (int i : sensors_) add(tr("Single: %1").arg(name(i)), {ui::LinkedViews::Mode::Single, i});
    for (std::size_t x = 0; x < sensors_.size(); ++x)
        for (std::size_t y = x + 1; y < sensors_.size(); ++y)
            add(tr("Swipe %1 | %2").arg(name(sensors_[x]), name(sensors_[y])), {ui::LinkedViews::Mode::Swipe, sensors_[x], sensors_[y]});
    for (std::size_t x = 0; x < sensors_.size(); ++x)
        for (std::size_t y = x + 1; y < sensors_.size(); ++y)
            add(tr("Blend %1 over %2").arg(name(sensors_[x]), name(sensors_[y])), {ui::LinkedViews::Mode::Blend, sensors_[x], sensors_[y]});
    mode_->setCurrentIndex(0);
    applyMode();
}

void TraineeView::applyMode()
{
    const QVariantList v = mode_->currentData().toList();
    if (v.size() != 3) return;
    const auto mode = static_cast<ui::LinkedViews::Mode>(v[0].toInt());
    const int a = v[1].toInt(), b = v[2].toInt();
    if (mode == ui::LinkedViews::Mode::Single) linked_->setSingle(a);
    else if (mode != ui::LinkedViews::Mode::SideBySide) linked_->setPair(a, b);
    linked_->setMode(mode);
    mix_->setEnabled(b >= 0);
}

void TraineeView::showSnapshot(std::shared_ptr<const core::Snapshot> snapshot)
{
    if (!snapshot) return;
    snap_ = std::move(snapshot);
    sar_->setGeometry(snap_->geometry);
    sar_->setLayer(snap_->image, true);
    histogram_->setImage(snap_->image);
    readout_->clear();
    linked_->clearCursor();
    // A new snapshot after a finished trial: the instructor has moved on, so do the sensors.
    if (finished_ && showingTrial()) showSensors();
    refreshImages();
}

void TraineeView::showSensorViews(std::shared_ptr<const core::SensorViews> views)
{
    views_ = std::move(views);
    refreshImages();
}

void TraineeView::setSarGain(double slope, double intercept)
{
    const core::RequestField& ir = core::requestField("params.gain.intercept");
    gain_ = std::clamp(static_cast<int>(std::lround(-intercept)), static_cast<int>(-ir.max), static_cast<int>(-ir.min));
    {
        const QSignalBlocker b1(sarGain_), b2(contrast_);
        sarGain_->setValue(SarPanel::positionForGain(gain_));
        contrast_->setValue(slope);
    }
    sarGainChanged();
}

void TraineeView::sarGainChanged()
{
    const double slope = contrast_->value(), intercept = -static_cast<double>(gain_);
    sarGainValue_->setText(signedGain(gain_));
    sar_->setGain(slope, intercept);
    histogram_->setLut(core::gainLut(slope, intercept));
    sarReset_->setEnabled(gain_ != 0 || slope != 1.0);
    if (snap_ && linked_->isVisibleTo(this)) linked_->setImage(0, greyImage(core::applyGain(snap_->image, slope, intercept)));
}

void TraineeView::refreshImages()
{
    if (!snap_) return;
    if (sensors_ == std::vector<int>{0}) return; // the SAR view alone: it applies the gain itself
    const double slope = contrast_->value(), intercept = -static_cast<double>(gain_);
    const bool matching = views_ && views_->planView == snap_->planView;
    QImage visual, ir;
    if (matching) {
        visual = bgrImage(views_->visual);
        if (!views_->radiance.empty()) {
            double level = irLevel_->value(), gain = irGain_->value();
            if (autoGain_->isChecked()) {
                core::autoLevelGain(views_->radiance, level, gain);
                const QSignalBlocker b1(irLevel_), b2(irGain_);
                irLevel_->setValue(level);
                irGain_->setValue(gain);
            }
            const auto pal = palette_->currentIndex() == 1 ? core::IrPalette::BlackHot : core::IrPalette::WhiteHot;
            ir = greyImage(core::irDisplay(views_->radiance, pal, level, gain));
        }
    }
    linked_->setImages({greyImage(core::applyGain(snap_->image, slope, intercept)), visual, ir},
                       {tr(kSensorNames[0]), tr(kSensorNames[1]), tr(kSensorNames[2])});
    linked_->setShown(sensors_);
    applyMode();
}

void TraineeView::showRangeAzimuth(QPointF p)
{
    if (!snap_) return;
    const int N = snap_->geometry->grid();
    if (p.x() < 0 || p.y() < 0 || p.x() >= N || p.y() >= N) {
        readout_->clear();
        return;
    }
    readout_->setText(SarPanel::rangeAzimuthText(*snap_, p.y(), p.x()));
}

void TraineeView::showTrial()
{
    finished_ = false;
    trial_->preparing();
    pages_->setCurrentWidget(trial_);
}

void TraineeView::showSensors() { pages_->setCurrentWidget(sensorPage_); }

bool TraineeView::showingTrial() const { return pages_->currentWidget() == trial_; }

void TraineeView::askToLeave()
{
    if (askForInstructorPin(this)) {
        emit leaveRequested();
        return;
    }
    // Still locked: the keys come back to this window.
    raise();
    activateWindow();
}

void TraineeView::closeEvent(QCloseEvent* e)
{
    // A window manager's close (Alt+F4, the title bar) is not a way out: only the PIN is.
    if (!released_) {
        e->ignore();
        return;
    }
    QWidget::closeEvent(e);
}

} // namespace sarsnap::app
