#include "panels/RequestPanel.h"

#include "FieldEditors.h"
#include "base/Units.h"
#include "Labels.h"
#include "MapView.h"
#include "RequestModel.h"
#include "sar/RequestValidation.h"
#include "SnapshotController.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace sarsnap::app {

using core::LatLon;

namespace {

/// A spin box whose range is the request field's (sar/RequestValidation.h).
QDoubleSpinBox* fieldSpin(QWidget* parent, const char* field, int decimals, double step, const QString& suffix, const QString& tip)
{
    const core::RequestField& r = core::requestField(field);
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(r.min, r.max);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setSuffix(suffix);
    s->setToolTip(tip + "\n" + RequestPanel::tr("Allowed: %1").arg(QString::fromStdString(core::describeRange(r))));
    s->setKeyboardTracking(false);
    if (std::string_view(field) != "maxRangeNmi") FieldEditors::tag(s, field); // the range box edits the distance, within that limit
    return s;
}

} // namespace

RequestPanel::RequestPanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(0, 0, 0, 0);
    col->setSpacing(4);
    map_ = new ui::MapView(this);
    col->addWidget(map_, 1);

    // Under the map: cursor position and the basemap dimmer.
    auto* under = new QHBoxLayout;
    cursor_ = new QLabel(this);
    cursor_->setMinimumWidth(10);
    cursor_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    under->addWidget(cursor_, 1);
    under->addWidget(new QLabel(tr("Basemap"), this));
    dim_ = new QSlider(Qt::Horizontal, this);
    dim_->setRange(0, 90);
    dim_->setValue(25);
    dim_->setMaximumWidth(120);
    dim_->setToolTip(tr("Dim the terrain and features under the map symbols"));
    under->addWidget(dim_);
    col->addLayout(under);

    // The fixed message line: always there, so a message never resizes the map.
    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    const int lines = 3;
    message_->setFixedHeight(message_->fontMetrics().lineSpacing() * lines + 10);
    message_->setFrameShape(QFrame::StyledPanel);
    message_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    message_->setObjectName("messageLine");
    col->addWidget(message_);

    const QString nmi = tr(" nmi"), deg = QString::fromUtf8("°");
    // The range is not a field of its own: the spin box offers up to the largest limit a request
    // may set, so a range over this request's limit is refused with the reason, never clamped.
    rangeSpin_ = fieldSpin(this, "maxRangeNmi", 2, 0.5, nmi, tr("Ground range from the ownship to the patch centre"));
    rangeSpin_->setMinimum(0);
    bearingSpin_ = new QDoubleSpinBox(this);
    bearingSpin_->setRange(0, 359.9);
    bearingSpin_->setWrapping(true);
    bearingSpin_->setDecimals(1);
    bearingSpin_->setSuffix(deg);
    bearingSpin_->setKeyboardTracking(false);
    bearingSpin_->setToolTip(tr("True bearing from the ownship to the patch centre"));
    altSpin_ = fieldSpin(this, "ownship.altFt", 0, 500, tr(" ft"), tr("Ownship altitude, feet above mean sea level"));
    headingSpin_ = fieldSpin(this, "ownship.headingDeg", 1, 5, deg, tr("Ownship true heading"));
    latSpin_ = fieldSpin(this, "patch.lat", 5, 0.001, deg, tr("Patch centre latitude (WGS84)"));
    lonSpin_ = fieldSpin(this, "patch.lon", 5, 0.001, deg, tr("Patch centre longitude (WGS84)"));
    scaleCombo_ = new QComboBox(this);
    for (double v : core::kReportScalesNmi)
        if (core::inRange(core::requestField("patch.scaleNmi"), v)) scaleCombo_->addItem(Labels::nmi(v), v);
    scaleCombo_->setToolTip(tr("Patch size (field of view side)"));
    FieldEditors::tag(scaleCombo_, "patch.scaleNmi");
    gridCombo_ = new QComboBox(this);
    for (int n : {256, 512, 1024, 2048, 4096})
        if (core::inRange(core::requestField("patch.grid"), n)) gridCombo_->addItem(tr("%1 x %1").arg(n), n);
    gridCombo_->setToolTip(tr("Snapshot size in pixels"));
    FieldEditors::tag(gridCombo_, "patch.grid");
    fidelityCombo_ = new QComboBox(this);
    for (core::Fidelity f : {core::Fidelity::Report1989, core::Fidelity::Fast, core::Fidelity::Default, core::Fidelity::Reference}) {
        fidelityCombo_->addItem(Labels::fidelity(f), QString::fromStdString(core::fidelityName(f)));
        fidelityCombo_->setItemData(fidelityCombo_->count() - 1, Labels::fidelityTip(f), Qt::ToolTipRole);
    }
    FieldEditors::tag(fidelityCombo_, "fidelity");
    fidelityCombo_->setToolTip(tr("Accuracy preset: the 1989 report's approximations up to the reference path"));

    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(8);
    grid->setVerticalSpacing(3);
    auto add = [&](int row, int c, const QString& label, QWidget* w) {
        auto* l = new QLabel(label, this);
        l->setBuddy(w);
        grid->addWidget(l, row, c * 2, Qt::AlignRight);
        grid->addWidget(w, row, c * 2 + 1);
    };
    add(0, 0, tr("&Range"), rangeSpin_);
    add(1, 0, tr("&Bearing"), bearingSpin_);
    add(2, 0, tr("&Scale"), scaleCombo_);
    add(3, 0, tr("&Grid"), gridCombo_);
    add(0, 1, tr("&Altitude"), altSpin_);
    add(1, 1, tr("&Heading"), headingSpin_);
    add(2, 1, tr("Patch lat."), latSpin_);
    add(3, 1, tr("Patch lon."), lonSpin_);
    add(4, 0, tr("&Fidelity"), fidelityCombo_);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    col->addLayout(grid);

    coords_ = new QLabel(this);
    coords_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    estimate_ = new QLabel(this);
    estimate_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    col->addWidget(coords_);
    col->addWidget(estimate_);

    auto* buttons = new QHBoxLayout;
    requestButton_ = new QPushButton(tr("Request snapshot"), this);
    requestButton_->setToolTip(tr("Simulate a SAR snapshot of the patch (F5)"));
    requestButton_->setDefault(true);
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->setEnabled(false);
    cancelButton_->setToolTip(tr("Stop the running snapshot; the previous one stays (Esc)"));
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->setTextVisible(true);
    progress_->setFormat(tr("idle"));
    progress_->setValue(0);
    buttons->addWidget(requestButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(progress_, 1);
    col->addLayout(buttons);
    beside_ = new QHBoxLayout;
    col->addLayout(beside_);

    connect(requestButton_, &QPushButton::clicked, this, &RequestPanel::requestClicked);
    connect(cancelButton_, &QPushButton::clicked, this, &RequestPanel::cancelClicked);
    connect(dim_, &QSlider::valueChanged, this, [this](int v) { map_->setBasemapDim(v / 100.0); });
    map_->setBasemapDim(dim_->value() / 100.0);

    // Controls -> model: only the control that changed is read back (the others show rounded
    // values and must not feed their rounding into the request).
    auto rangeBearing = [this] { model_->setRangeBearing(rangeSpin_->value(), bearingSpin_->value()); };
    connect(rangeSpin_, &QDoubleSpinBox::valueChanged, this, rangeBearing);
    connect(bearingSpin_, &QDoubleSpinBox::valueChanged, this, rangeBearing);
    connect(altSpin_, &QDoubleSpinBox::valueChanged, this, [this](double v) { model_->setAltitude(v); });
    connect(headingSpin_, &QDoubleSpinBox::valueChanged, this, [this](double v) { model_->setHeading(v); });
    auto centre = [this] { model_->setPatchCentre({latSpin_->value(), lonSpin_->value()}); };
    connect(latSpin_, &QDoubleSpinBox::valueChanged, this, centre);
    connect(lonSpin_, &QDoubleSpinBox::valueChanged, this, centre);
    connect(scaleCombo_, &QComboBox::currentIndexChanged, this, [this] { model_->setScale(scaleCombo_->currentData().toDouble()); });
    connect(gridCombo_, &QComboBox::currentIndexChanged, this, [this] { model_->setGrid(gridCombo_->currentData().toInt()); });
    connect(fidelityCombo_, &QComboBox::currentIndexChanged, this,
            [this] { model_->setFidelity(core::parseFidelity(fidelityCombo_->currentData().toString().toStdString())); });
    connect(map_, &ui::MapView::patchCenterPicked, this, [this](LatLon c) { model_->setPatchCentre(c); });
    connect(map_, &ui::MapView::ownshipDragged, this, [this](LatLon p) { model_->setOwnshipPosition(p); });
    connect(map_, &ui::MapView::cursorMoved, this, [this](LatLon p, double el, bool on) {
        const QString where = tr("%1, %2").arg(Labels::num(p.latDeg, 5), Labels::num(p.lonDeg, 5));
        cursor_->setText(on ? tr("%1  elevation %2 m").arg(where, Labels::num(el, 0)) : tr("%1  (off the DEM)").arg(where));
    });
    // Model -> controls; a change that is applied clears the last message (a refusal or an
    // error that is over: the operator has moved on).
    connect(model_, &RequestModel::changed, this, &RequestPanel::sync);
    connect(model_, &RequestModel::refused, this, [this](const QString& why) { showMessage(why, MessageKind::Refusal); });
    connect(model_, &RequestModel::accepted, this, &RequestPanel::clearMessage);
    connect(model_, &RequestModel::sceneChanged, this, [this] {
        framed_ = false;
        cursor_->clear(); // the old scene's position and elevation
    });
    setEnabled(false); // until a scene is loaded
    clearMessage();
    sync();
}

void RequestPanel::showMessage(const QString& text, MessageKind kind)
{
    message_->setText(text);
    message_->setToolTip(text);
    kind_ = text.isEmpty() ? MessageKind::Info : kind;
    switch (kind_) {
    case MessageKind::Info: message_->setStyleSheet("QLabel#messageLine { color: palette(text); padding: 2px; }"); break;
    case MessageKind::Refusal:
        message_->setStyleSheet("QLabel#messageLine { color: #a00000; background: #fff0e8; font-weight: bold; padding: 2px; }");
        break;
    case MessageKind::Error:
        message_->setStyleSheet("QLabel#messageLine { color: #ffffff; background: #a02020; font-weight: bold; padding: 2px; }");
        break;
    }
}

void RequestPanel::clearMessage()
{
    if (standing_.isEmpty()) showMessage({}, MessageKind::Info);
    else showMessage(standing_, MessageKind::Error);
}

void RequestPanel::setStandingMessage(const QString& text)
{
    standing_ = text;
    clearMessage();
}

void RequestPanel::setRunning(bool running)
{
    cancelButton_->setEnabled(running);
    cancelButton_->setText(tr("Cancel"));
    if (!running) {
        progress_->setValue(0);
        progress_->setFormat(tr("idle"));
        refreshEstimate(); // the run just measured may have moved the calibration
    }
}

void RequestPanel::setProgress(int percent, const QString& stage)
{
    progress_->setValue(percent);
    progress_->setFormat(tr("%1… %p %").arg(stage));
}

void RequestPanel::setCancelling()
{
    cancelButton_->setText(tr("Cancelling…"));
    cancelButton_->setEnabled(false);
    progress_->setFormat(tr("Cancelling…"));
}

void RequestPanel::sync()
{
    const core::SnapshotRequest& r = model_->request();
    const auto& p = r.patch;
    {
        const QSignalBlocker b1(latSpin_), b2(lonSpin_), b3(rangeSpin_), b4(bearingSpin_), b5(altSpin_), b6(headingSpin_), b7(scaleCombo_),
            b8(gridCombo_), b9(fidelityCombo_);
        latSpin_->setValue(p.center.latDeg);
        lonSpin_->setValue(p.center.lonDeg);
        rangeSpin_->setValue(model_->rangeNmi());
        bearingSpin_->setValue(model_->bearingDeg());
        altSpin_->setValue(p.ownship.altFt);
        headingSpin_->setValue(p.ownship.headingDeg);
        int si = scaleCombo_->findData(p.scaleNmi);
        if (si < 0) {
            scaleCombo_->addItem(Labels::nmi(p.scaleNmi), p.scaleNmi);
            si = scaleCombo_->count() - 1;
        }
        scaleCombo_->setCurrentIndex(si);
        int gi = gridCombo_->findData(p.grid);
        if (gi < 0) {
            gridCombo_->addItem(tr("%1 x %1").arg(p.grid), p.grid);
            gi = gridCombo_->count() - 1;
        }
        gridCombo_->setCurrentIndex(gi);
        fidelityCombo_->setCurrentIndex(fidelityCombo_->findData(QString::fromStdString(core::fidelityName(r.fidelity))));
    }
    const core::PatchRequest drawn = map_->request();
    map_->setRequest(p, r.limits.maxRangeNmi);
    if (model_->hasScene() && !framed_) {
        map_->frameRequest();
        framed_ = true;
    } else if (model_->hasScene()) {
        // An edit that moved the patch or the aircraft off the visible map re-frames it, so both
        // are in view; a zoom of the operator's own is kept while nothing moves out of it.
        auto moved = [](LatLon a, LatLon b) { return a.latDeg != b.latDeg || a.lonDeg != b.lonDeg; };
        const bool patchOut = moved(drawn.center, p.center) && !map_->isOnScreen(p.center);
        const bool ownOut = moved(drawn.ownship.position, p.ownship.position) && !map_->isOnScreen(p.ownship.position);
        if (patchOut || ownOut) map_->frameRequest();
    }
    coords_->setText(tr("Ownship %1, %2 · %3 · heading %4")
                         .arg(Labels::num(p.ownship.position.latDeg, 5), Labels::num(p.ownship.position.lonDeg, 5),
                              Labels::feet(p.ownship.altFt), Labels::degrees(p.ownship.headingDeg)));
    refreshEstimate();
}

void RequestPanel::refreshEstimate()
{
    const core::SnapshotRequest& r = model_->request();
    const auto e = SnapshotController::estimate(r);
    const QString time = e.ms < 1000 ? tr("%1 ms").arg(Labels::num(e.ms, 0)) : tr("%1 s").arg(Labels::num(e.ms / 1000, 1));
    const QString mem = tr("%1 MB").arg(Labels::num(e.bytes / 1e6, 0));
    estimate_->setText(tr("Estimate on this workstation: about %1, %2 of layers").arg(time, mem));
    estimate_->setStyleSheet(e.ms > 3000 ? "color: #b06000; font-weight: bold;" : "");
    const double factor = SnapshotController::calibrationFactor(r.fidelity);
    estimate_->setToolTip(
        tr("From the README's bench (default scene, 20 nmi, two cores), times %1 as measured by this workstation's own snapshots "
           "at this preset; a heavy request can be cancelled (Esc)")
            .arg(Labels::num(factor, 2)));
}

void RequestPanel::addBesideRequest(QWidget* w) { beside_->addWidget(w, beside_->count() == 0 ? 0 : 1); }

} // namespace sarsnap::app
