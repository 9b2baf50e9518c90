#include "panels/PerspectivePanel.h"
#include "BackgroundJobs.h"

#include "FieldEditors.h"
#include "RequestModel.h"
#include "OtwScene.h"
#include "PerspectiveView.h"
#include "patch/TerrainMesh.h"
#include "sar/RequestValidation.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>
#include <sstream>

namespace sarsnap::app {

struct PerspectivePanel::Prepared {
    std::string key;
    ui::OtwInputs inputs;
    ui::DrapeImage drape;
    double ms = 0;
    QString error;
};

PerspectivePanel::PerspectivePanel(RequestModel* model, QWidget* parent) : QWidget(parent), model_(model)
{
    auto* layout = new QVBoxLayout(this);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Polygons:"), this));
    polygons_ = new QSpinBox(this);
    polygons_->setObjectName("otwPolygons");
    const core::RequestField& pr = core::requestField("polygons"); // the core's range, not a copy of it
    polygons_->setRange(static_cast<int>(pr.min), static_cast<int>(pr.max));
    polygons_->setSingleStep(1000);
    polygons_->setGroupSeparatorShown(true);
    polygons_->setKeyboardTracking(false);
    polygons_->setToolTip(tr("Triangle budget of the visual database's terrain (AVTS: 4,000)"));
    FieldEditors::tag(polygons_, "polygons");
    row->addWidget(polygons_);
    row->addWidget(new QLabel(tr("Radar terrain:"), this));
    correlation_ = new QComboBox(this);
    correlation_->setObjectName("otwCorrelation");
    FieldEditors::tag(correlation_, "correlation");
    correlation_->addItem(tr("High density (full DEM, SAR-only features)"), QString("high-density"));
    correlation_->addItem(tr("Correlated (this mesh, visual features)"), QString("correlated"));
    row->addWidget(correlation_);
    smooth_ = new QCheckBox(tr("Smooth edges"), this);
    smooth_->setObjectName("otwSmooth");
    smooth_->setChecked(true);
    smooth_->setToolTip(tr("4x multisampling in VTK's framebuffer; about halves the frame rate with software OpenGL"));
    row->addWidget(smooth_);
    ownship_ = new QPushButton(tr("Return to ownship"), this);
    ownship_->setObjectName("otwOwnship");
    row->addWidget(ownship_);
    row->addStretch(1);
    layout->addLayout(row);
    view_ = new ui::PerspectiveView(this);
    layout->addWidget(view_, 1);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    // What draws the view (the OpenGL widget, or the read-back fallback and why), on its own line.
    hostingLabel_ = new QLabel(view_->hostingDescription(), this);
    hostingLabel_->setObjectName("otwHosting");
    layout->addWidget(hostingLabel_);

    debounce_ = new QTimer(this);
    debounce_->setSingleShot(true);
    debounce_->setInterval(150);
    connect(debounce_, &QTimer::timeout, this, &PerspectivePanel::rebuildIfNeeded);
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<Prepared>>::finished, this, &PerspectivePanel::onPrepared);
    connect(model_, &RequestModel::changed, this, &PerspectivePanel::requestChanged);
    connect(model_, &RequestModel::sceneChanged, this, &PerspectivePanel::requestChanged);
    connect(ownship_, &QPushButton::clicked, view_, &ui::PerspectiveView::returnToOwnship);
    connect(smooth_, &QCheckBox::toggled, this, [this](bool on) { view_->setMultiSamples(on ? 4 : 0); });
    connect(polygons_, &QSpinBox::valueChanged, this, [this](int n) {
        if (n == model_->request().polygons) return;
        core::SnapshotRequest r = model_->request();
        r.polygons = n;
        model_->setRequest(r); // refused values come back through changed()
    });
    connect(correlation_, &QComboBox::currentIndexChanged, this, [this](int) {
        core::SnapshotRequest r = model_->request();
        const auto c = core::parseCorrelation(correlation_->currentData().toString().toStdString());
        if (c == r.correlation) return;
        r.correlation = c;
        model_->setRequest(r);
    });
    requestChanged();
}

PerspectivePanel::~PerspectivePanel() { watcher_.waitForFinished(); }

std::string PerspectivePanel::keyOf(const core::SnapshotRequest& r) const
{
    std::ostringstream k;
    k.precision(17);
    k << model_->scene().get() << ' ' << r.patch.center.latDeg << ' ' << r.patch.center.lonDeg << ' ' << r.patch.scaleNmi << ' '
      << r.patch.grid << ' ' << r.patch.ownship.position.latDeg << ' ' << r.patch.ownship.position.lonDeg << ' ' << r.patch.ownship.altFt
      << ' ' << r.patch.ownship.headingDeg << ' ' << r.polygons;
    return k.str();
}

void PerspectivePanel::requestChanged()
{
    const core::SnapshotRequest& r = model_->request();
    const QSignalBlocker b1(polygons_), b2(correlation_);
    polygons_->setValue(r.polygons);
    correlation_->setCurrentIndex(r.correlation == core::Correlation::Correlated ? 1 : 0);
    debounce_->start();
}

void PerspectivePanel::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    debounce_->start();
}

void PerspectivePanel::rebuildIfNeeded()
{
    // Only what is seen is prepared: a hidden tab waits until it is shown.
    if (!isVisible() || !model_->scene()) return;
    const core::SnapshotRequest req = model_->request();
    const std::string key = keyOf(req);
    if (key == shownKey_) return;
    if (watcher_.isRunning()) {
        if (key != runningKey_) debounce_->start(); // try again once the running one is done
        return;
    }
    runningKey_ = key;
    status_->setText(tr("Building the visual database's terrain (%1 polygons)...").arg(req.polygons));
    const auto scene = model_->scene();
    watcher_.setFuture(runInBackground([scene, req, key]() {
        auto p = std::make_shared<Prepared>();
        p->key = key;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const core::PatchGeometry g(req.patch, req.limits);
            auto mesh = std::make_shared<const core::TerrainMesh>(core::buildTerrainMesh(*scene, g, req.polygons));
            p->inputs = ui::prepareOtw(*scene, g, mesh);
            // The patch drape: the plan view's materials at the snapshot grid, visual features only.
            core::PlanViewParams params;
            params.texture = false;
            const core::PlanView pv = core::buildPlanView(*scene, g, params, core::PlanViewSource{nullptr, true});
            p->drape = ui::drapeOnPatch(g, ui::materialColours(pv, scene->materials()));
        } catch (const std::exception& e) {
            p->error = QString::fromStdString(e.what());
        }
        p->ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return p;
    }));
}

void PerspectivePanel::onPrepared()
{
    const std::shared_ptr<Prepared> p = watcher_.result();
    runningKey_.clear();
    if (!p->error.isEmpty()) {
        shownKey_ = p->key; // not retried until the request changes
        status_->setText(tr("No out-the-window view: %1").arg(p->error));
    } else {
        view_->setScene(p->inputs, &p->drape);
        shownKey_ = p->key;
        const core::TerrainMesh& m = *p->inputs.mesh;
        status_->setText(tr("%1 terrain triangles (budget %2), %3 buildings; terrain error against the DEM: max %4 m, RMS %5 m "
                            "(in the patch %6 / %7 m); prepared in %8 ms")
                             .arg(m.triangles.size())
                             .arg(m.budget)
                             .arg(view_->otwScene().buildings())
                             .arg(m.maxErrorM, 0, 'f', 1)
                             .arg(m.rmsErrorM, 0, 'f', 1)
                             .arg(m.patchMaxErrorM, 0, 'f', 1)
                             .arg(m.patchRmsErrorM, 0, 'f', 1)
                             .arg(p->ms, 0, 'f', 0));
        hostingLabel_->setText(view_->hostingDescription());
        emit sceneShown();
    }
    if (keyOf(model_->request()) != shownKey_) debounce_->start();
}

} // namespace sarsnap::app
