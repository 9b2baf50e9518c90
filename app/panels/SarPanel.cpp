#include "panels/SarPanel.h"

#include "FieldEditors.h"
#include "base/Units.h"
#include "GainHistogram.h"
#include "RequestModel.h"
#include "sar/Gain.h"
#include "sar/RequestValidation.h"
#include "SarView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace sarsnap::app {

namespace {

/// A layer as 8-bit for display: the final image as is; others scaled to their range.
cv::Mat layerToByte(const core::Snapshot& s, SarLayer layer)
{
    cv::Mat out;
    switch (layer) {
    case SarLayer::Reflectivity: s.planView->reflectivity.convertTo(out, CV_8U); break;
    case SarLayer::Elevation: cv::normalize(s.planView->elevation, out, 0, 255, cv::NORM_MINMAX, CV_8U); break;
    case SarLayer::ShadowMask: out = s.shadows->mask * 255; break;
    case SarLayer::Incidence: s.incidence->iDotN.convertTo(out, CV_8U, 127.5, 127.5); break;
    case SarLayer::Final: out = s.image; break;
    }
    return out;
}

QDoubleSpinBox* greySpin(QWidget* parent, const char* field, const QString& tip)
{
    const core::RequestField& r = core::requestField(field);
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(r.min, r.max); // the special -1 is the "from mode" box, not a number to type
    s->setDecimals(1);
    s->setSingleStep(1);
    s->setKeyboardTracking(false);
    s->setToolTip(tip + "\n" + SarPanel::tr("Allowed: %1").arg(QString::fromStdString(core::describeRange(r))));
    FieldEditors::tag(s, field);
    return s;
}

QString signedGain(int g)
{
    const QString n = QLocale().toString(std::abs(g));
    return g > 0 ? "+" + n : (g < 0 ? QString(QChar(0x2212)) + n : n);
}

} // namespace

SarPanel::SarPanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(4, 4, 4, 4);
    col->setSpacing(4);
    // Caption and stale mark share one row of fixed height: neither moves the image.
    auto* top = new QHBoxLayout;
    caption_ = new QLabel(this);
    caption_->setWordWrap(true);
    caption_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    caption_->setFixedHeight(caption_->fontMetrics().lineSpacing() * 3 + 6);
    caption_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    top->addWidget(caption_, 1);
    // One short line that always fits; what to do about it is in the tooltip.
    staleLabel_ = new QLabel(tr("Stale — request changed"), this);
    staleLabel_->setToolTip(tr("The request has changed since this image was made. Request a new snapshot (F5) "
                               "or recall a history entry."));
    staleLabel_->setStyleSheet("background: #ff9a1e; color: black; font-weight: bold; padding: 2px 8px;");
    staleLabel_->setAlignment(Qt::AlignCenter);
    staleLabel_->ensurePolished(); // the bold font of the style sheet is in the size hint
    staleLabel_->setFixedSize(staleLabel_->sizeHint().width() + 4, caption_->fontMetrics().lineSpacing() * 3 + 6);
    QSizePolicy keep = staleLabel_->sizePolicy();
    keep.setRetainSizeWhenHidden(true);
    staleLabel_->setSizePolicy(keep);
    staleLabel_->hide();
    top->addWidget(staleLabel_);
    col->addLayout(top);
    sar_ = new ui::SarView(this);
    col->addWidget(sar_, 1);

    // Display row: layer, the operator's gain, slope, histogram with the LUT.
    auto* display = new QHBoxLayout;
    layerLabel_ = new QLabel(tr("Layer"), this);
    layerCombo_ = new QComboBox(this);
    for (SarLayer l : kSarLayers) layerCombo_->addItem(Labels::layer(l), static_cast<int>(l));
    layerCombo_->setToolTip(tr("Which layer of the snapshot to show"));
    display->addWidget(layerLabel_);
    display->addWidget(layerCombo_);
    display->addSpacing(8);
    const core::RequestField& ir = core::requestField("params.gain.intercept");
    gainSlider_ = new QSlider(Qt::Horizontal, this);
    // About a pixel per grey level over the fine middle (a 73 px drag is about +70, not +216).
    gainSlider_->setRange(positionForGain(static_cast<int>(-ir.max)), positionForGain(static_cast<int>(-ir.min)));
    gainSlider_->setValue(0);
    gainSlider_->setSingleStep(1);
    gainSlider_->setPageStep(8);
    gainSlider_->setMinimumWidth(gainSlider_->maximum() - gainSlider_->minimum() + 16);
    gainSlider_->setToolTip(tr("Receiver gain: right is brighter (grey levels added before the slope; "
                               "the report's LUT moves its x-intercept left)"));
    gainValue_ = new QLabel(this);
    gainValue_->setMinimumWidth(gainValue_->fontMetrics().horizontalAdvance("+255") + 6);
    gainValue_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    gainReset_ = new QPushButton(tr("Reset"), this);
    gainReset_->setToolTip(tr("Gain 0, slope 1: the image as simulated"));
    const core::RequestField& sr = core::requestField("params.gain.slope");
    slopeSpin_ = new QDoubleSpinBox(this);
    slopeSpin_->setRange(sr.min, sr.max);
    slopeSpin_->setDecimals(2);
    slopeSpin_->setSingleStep(0.1);
    slopeSpin_->setValue(1.0);
    slopeSpin_->setToolTip(tr("Contrast: the LUT's slope, displayed levels per input level"));
    FieldEditors::tag(slopeSpin_, "params.gain.slope");
    display->addWidget(new QLabel(tr("Gain"), this));
    display->addWidget(gainSlider_, 2);
    display->addWidget(gainValue_);
    display->addSpacing(12);
    display->addWidget(new QLabel(tr("Contrast"), this));
    display->addWidget(slopeSpin_);
    display->addWidget(gainReset_);
    histogram_ = new ui::GainHistogram(this);
    histogram_->setFixedSize(220, 64);
    display->addWidget(histogram_);
    col->addLayout(display);

    // Simulation row (instructor only): mode, noise sigma and threshold, seed.
    simRow_ = new QWidget(this);
    auto* sim = new QHBoxLayout(simRow_);
    sim->setContentsMargins(0, 0, 0, 0);
    modeCombo_ = new QComboBox(simRow_);
    modeCombo_->setToolTip(tr("Radar mode: sets the speckle (Rayleigh noise) scale"));
    sigmaSpin_ = greySpin(simRow_, "params.noise.sigma", tr("Noise scale sigma in grey levels (standard deviation 0.655 sigma)"));
    sigmaMode_ = new QCheckBox(tr("from mode"), simRow_);
    sigmaMode_->setToolTip(tr("Use the radar mode's sigma (the box shows the value in use)"));
    thresholdSpin_ = greySpin(simRow_, "params.noise.threshold", tr("No noise below this intensity (shadow, water, roads)"));
    thresholdMode_ = new QCheckBox(tr("from mode"), simRow_);
    thresholdMode_->setToolTip(tr("Use the radar mode's threshold (the box shows the value in use)"));
    seedSpin_ = new QSpinBox(simRow_);
    seedSpin_->setRange(0, 1000000000);
    seedSpin_->setKeyboardTracking(false);
    seedSpin_->setToolTip(tr("Noise seed: the same seed gives the same speckle"));
    sim->addWidget(new QLabel(tr("Mode"), simRow_));
    sim->addWidget(modeCombo_);
    sim->addSpacing(8);
    sim->addWidget(new QLabel(tr("Noise σ"), simRow_));
    sim->addWidget(sigmaSpin_);
    sim->addWidget(sigmaMode_);
    sim->addSpacing(8);
    sim->addWidget(new QLabel(tr("Threshold"), simRow_));
    sim->addWidget(thresholdSpin_);
    sim->addWidget(thresholdMode_);
    sim->addSpacing(8);
    sim->addWidget(new QLabel(tr("Seed"), simRow_));
    sim->addWidget(seedSpin_);
    sim->addStretch();
    col->addWidget(simRow_);

    readout_ = new QLabel(this);
    readout_->setFixedHeight(readout_->fontMetrics().lineSpacing() * 2 + 4);
    readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    col->addWidget(readout_);

    connect(layerCombo_, &QComboBox::currentIndexChanged, this, &SarPanel::showLayer);
    connect(gainSlider_, &QSlider::valueChanged, this, &SarPanel::gainChanged);
    connect(slopeSpin_, &QDoubleSpinBox::valueChanged, this, &SarPanel::gainChanged);
    connect(gainReset_, &QPushButton::clicked, this, &SarPanel::resetGain);
    connect(sar_, &ui::SarView::cursorOverPixel, this, &SarPanel::updateReadout);
    connect(modeCombo_, &QComboBox::currentIndexChanged, this, &SarPanel::noiseControlsEdited);
    connect(sigmaSpin_, &QDoubleSpinBox::valueChanged, this, &SarPanel::noiseControlsEdited);
    connect(thresholdSpin_, &QDoubleSpinBox::valueChanged, this, &SarPanel::noiseControlsEdited);
    connect(sigmaMode_, &QCheckBox::toggled, this, &SarPanel::noiseControlsEdited);
    connect(thresholdMode_, &QCheckBox::toggled, this, &SarPanel::noiseControlsEdited);
    connect(seedSpin_, &QSpinBox::valueChanged, this, &SarPanel::noiseControlsEdited);
    connect(model_, &RequestModel::changed, this, [this] {
        sync();
        updateStale();
    });
    gainChanged();
    sync();
    clear();
}

void SarPanel::setModes(const core::RadarModeTable* modes)
{
    const QSignalBlocker b(modeCombo_);
    modeCombo_->clear();
    if (modes)
        for (const auto& [name, mode] : modes->modes()) {
            modeCombo_->addItem(Labels::mode(name), QString::fromStdString(name));
            modeCombo_->setItemData(
                modeCombo_->count() - 1,
                tr("%1 (sigma %2): %3")
                    .arg(QString::fromStdString(name), Labels::num(mode.sigma, 1), QString::fromStdString(mode.description)),
                Qt::ToolTipRole);
        }
    sync();
}

void SarPanel::showSnapshot(std::shared_ptr<const core::Snapshot> snapshot, const QDateTime& time, const QString& sceneName)
{
    shown_ = std::move(snapshot);
    const core::SnapshotRequest& r = shown_->request;
    const auto& p = r.patch;
    const double rangeNmi = core::mToNmi(shown_->geometry->centerRangeM());
    const double bearing = std::fmod(shown_->geometry->bearingFromOwnshipDeg() + 360.0, 360.0);
    caption_->setText(tr("<b>%1</b> · %2<br>patch %3, %4 · range %5 at %6<br>scale %7 · %8 · heading %9 · %10 preset · %11")
                          .arg(sceneName.toHtmlEscaped(), time.toString("HH:mm:ss"), Labels::num(p.center.latDeg, 5),
                               Labels::num(p.center.lonDeg, 5), Labels::nmi(std::round(rangeNmi * 100) / 100), Labels::degrees(bearing, 0),
                               Labels::nmi(p.scaleNmi), Labels::feet(p.ownship.altFt), Labels::degrees(p.ownship.headingDeg, 0))
                          .arg(Labels::fidelity(r.fidelity), Labels::mode(r.mode)));
    sar_->setGeometry(shown_->geometry);
    showLayer();
    updateStale();
}

void SarPanel::clear(const QString& placeholder)
{
    shown_.reset();
    sar_->clear();
    sar_->setPlaceholder(placeholder.isEmpty() ? tr("No snapshot yet: press Request (F5)") : placeholder);
    histogram_->setImage({});
    caption_->setText(tr("No image"));
    readout_->clear();
    updateStale();
}

void SarPanel::showLayer()
{
    if (!shown_) return;
    const SarLayer l = layer();
    const cv::Mat img = layerToByte(*shown_, l);
    sar_->setLayer(img, l == SarLayer::Final);
    histogram_->setImage(img);
}

SarLayer SarPanel::layer() const { return static_cast<SarLayer>(layerCombo_->currentData().toInt()); }

void SarPanel::setLayer(SarLayer l) { layerCombo_->setCurrentIndex(layerCombo_->findData(static_cast<int>(l))); }

int SarPanel::gainAtPosition(int position)
{
    const core::RequestField& ir = core::requestField("params.gain.intercept");
    const int a = std::abs(position);
    const int g = a <= kFineGain ? a : kFineGain + (a - kFineGain) * kCoarseStep;
    return position >= 0 ? std::min(g, static_cast<int>(-ir.min)) : std::max(-g, static_cast<int>(-ir.max));
}

int SarPanel::positionForGain(int gain)
{
    const int a = std::abs(gain);
    const int p = a <= kFineGain ? a : kFineGain + (a - kFineGain + kCoarseStep - 1) / kCoarseStep;
    return gain >= 0 ? p : -p;
}

int SarPanel::operatorGain() const { return gain_; }

void SarPanel::setOperatorGain(int gain)
{
    const core::RequestField& ir = core::requestField("params.gain.intercept");
    gain_ = std::clamp(gain, static_cast<int>(-ir.max), static_cast<int>(-ir.min));
    {
        const QSignalBlocker b(gainSlider_);
        gainSlider_->setValue(positionForGain(gain_));
    }
    gainChanged();
}

double SarPanel::slope() const { return slopeSpin_->value(); }

void SarPanel::resetGain()
{
    {
        const QSignalBlocker b1(gainSlider_), b2(slopeSpin_);
        gainSlider_->setValue(0);
        slopeSpin_->setValue(1.0);
    }
    gain_ = 0;
    gainChanged();
}

void SarPanel::gainChanged()
{
    // The operator's gain g (right = brighter) is the report's LUT with its x-intercept at -g.
    if (sender() == gainSlider_) gain_ = gainAtPosition(gainSlider_->value());
    const double slope = slopeSpin_->value(), intercept = -static_cast<double>(gain_);
    gainValue_->setText(signedGain(gain_));
    sar_->setGain(slope, intercept);
    histogram_->setLut(core::gainLut(slope, intercept));
    gainReset_->setEnabled(gain_ != 0 || slope != 1.0);
    model_->setGain(slope, intercept);
}

void SarPanel::sync()
{
    const core::SnapshotRequest& r = model_->request();
    const QSignalBlocker b1(modeCombo_), b2(sigmaSpin_), b3(thresholdSpin_), b4(sigmaMode_), b5(thresholdMode_), b6(seedSpin_),
        b7(gainSlider_), b8(slopeSpin_);
    int mi = modeCombo_->findData(QString::fromStdString(r.mode));
    if (mi < 0) {
        modeCombo_->addItem(Labels::mode(r.mode), QString::fromStdString(r.mode));
        mi = modeCombo_->count() - 1;
    }
    modeCombo_->setCurrentIndex(mi);
    // The value in use, with the "from mode" state, never the -1 of the file.
    sigmaMode_->setChecked(model_->sigmaFromMode());
    sigmaSpin_->setEnabled(!model_->sigmaFromMode());
    sigmaSpin_->setValue(std::max(0.0, model_->sigmaInUse()));
    thresholdMode_->setChecked(model_->thresholdFromMode());
    thresholdSpin_->setEnabled(!model_->thresholdFromMode());
    thresholdSpin_->setValue(std::max(0.0, model_->thresholdInUse()));
    seedSpin_->setValue(static_cast<int>(std::min<std::uint64_t>(r.seed, 1000000000)));
    gain_ = static_cast<int>(std::lround(-r.params.gain.intercept));
    gainSlider_->setValue(positionForGain(gain_));
    slopeSpin_->setValue(r.params.gain.slope);
    gainValue_->setText(signedGain(gain_));
    sar_->setGain(slopeSpin_->value(), -static_cast<double>(gain_));
    histogram_->setLut(core::gainLut(slopeSpin_->value(), -static_cast<double>(gain_)));
}

void SarPanel::noiseControlsEdited()
{
    const bool wasCurrent = shown_ && !stale_;
    bool applied = true;
    QObject* from = sender();
    if (from == modeCombo_) applied = model_->setMode(modeCombo_->currentData().toString().toStdString());
    else if (from == seedSpin_) applied = model_->setSeed(static_cast<std::uint64_t>(seedSpin_->value()));
    else
        applied = model_->setNoise(sigmaMode_->isChecked() ? std::nullopt : std::optional<double>(sigmaSpin_->value()),
                                   thresholdMode_->isChecked() ? std::nullopt : std::optional<double>(thresholdSpin_->value()));
    // Noise controls act on the image on screen: only the noise stage re-runs.
    if (applied && wasCurrent && stale_) emit noiseEdited();
}

void SarPanel::updateStale()
{
    stale_ = shown_ && requestKey(model_->request()) != requestKey(shown_->request);
    sar_->setStale(stale_);
    staleLabel_->setVisible(stale_);
}

QString SarPanel::rangeAzimuthText(const core::Snapshot& s, double row, double col)
{
    const core::LatLon p = s.geometry->pixelToLatLon(row, col);
    const auto g = core::geodesicInverse(s.request.patch.ownship.position, p);
    const double az = core::wrap180(g.azimuth1Deg - s.geometry->bearingFromOwnshipDeg());
    return tr("range %1  azimuth %2 from the line of sight")
        .arg(Labels::nmi(std::round(core::mToNmi(g.distanceM) * 1000) / 1000), Labels::degrees(az, 2));
}

void SarPanel::updateReadout(int row, int col)
{
    if (!shown_ || row < 0 || col < 0 || row >= shown_->image.rows || col >= shown_->image.cols) {
        readout_->clear();
        return;
    }
    const core::Snapshot& s = *shown_;
    const core::LatLon p = s.geometry->pixelToLatLon(row + 0.5, col + 0.5);
    const QString rangeAz = rangeAzimuthText(s, row + 0.5, col + 0.5);
    const QString values = tr("final %1  reflectivity %2  elevation %3 m  height %4 m  %5  I.N %6")
                               .arg(s.image.at<std::uint8_t>(row, col))
                               .arg(Labels::num(s.planView->reflectivity.at<float>(row, col), 0))
                               .arg(Labels::num(s.planView->elevation.at<float>(row, col), 1))
                               .arg(Labels::num(s.planView->height.at<float>(row, col), 1))
                               .arg(s.shadows->mask.at<std::uint8_t>(row, col) ? tr("lit") : tr("shadow"))
                               .arg(Labels::num(s.incidence->iDotN.at<float>(row, col), 3));
    readout_->setText(
        tr("row %1 col %2  %3, %4  %5\n%6").arg(row).arg(col).arg(Labels::num(p.latDeg, 6), Labels::num(p.lonDeg, 6), rangeAz, values));
}

} // namespace sarsnap::app
