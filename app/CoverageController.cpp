#include "CoverageController.h"
#include "BackgroundJobs.h"

#include "RequestModel.h"
#include "base/Units.h"
#include "panels/RequestPanel.h"
#include "CoverageOverlay.h"
#include "MapView.h"
#include "patch/PlanView.h"
#include "patch/Shadows.h"
#include "scene/Scene.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QtConcurrent>
#include <QElapsedTimer>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace sarsnap::app {

using namespace core;

struct CoverageController::Cancel : Progress {
    std::atomic<bool> stop{false};
    void update(double) const override {}
    bool isCancelRequested() const override { return stop.load(); }
};

namespace {

std::string coverageKey(const SnapshotRequest& r, const Scene* scene, int cells)
{
    std::ostringstream s;
    s.precision(10);
    s << scene << ' ' << r.patch.ownship.position.latDeg << ' ' << r.patch.ownship.position.lonDeg << ' ' << r.patch.ownship.altFt << ' '
      << r.params.shadow.curvature << ' ' << r.params.shadow.kFactor << ' ' << cells;
    return s.str();
}

} // namespace

CoveragePrediction predictPatch(const Scene& scene, const SnapshotRequest& request, int grid)
{
    CoveragePrediction out;
    PatchRequest pr = request.patch;
    pr.grid = grid;
    const PatchGeometry g(pr, request.limits);
    PlanViewParams pv = request.params.planView;
    pv.supersample = 1; // reflectivity anti-aliasing does not move a shadow
    pv.texture = false;
    const PlanView view = buildPlanView(scene, g, pv);
    const ShadowResult sh = computeShadows(scene, g, view, request.params.shadow);
    out.patchShadowFraction = static_cast<double>(sh.shadowedPixels) / (static_cast<double>(grid) * grid);
    const EarthModel earth = earthModelOf(request.params.shadow);
    const double hC = scene.elevation(pr.center).elevationM;
    const double nearM = g.groundRangeOfRowM(grid - 1) + g.pixelSizeM() / 2, farM = g.groundRangeOfRowM(0) - g.pixelSizeM() / 2;
    out.depressionNearDeg = g.depressionDeg(nearM, hC, earth);
    out.depressionCentreDeg = g.depressionDeg(g.centerRangeM(), hC, earth);
    out.depressionFarDeg = g.depressionDeg(farM, hC, earth);
    return out;
}

CoverageController::CoverageController(RequestModel* model, RequestPanel* panel, QObject* parent)
    : QObject(parent), model_(model), panel_(panel)
{
    pool_.setMaxThreadCount(1);
    check_ = new QCheckBox(tr("Coverage"), panel);
    check_->setChecked(true);
    check_->setToolTip(tr("Shade the ground the radar cannot see from the ownship at its altitude (out to the range limit)"));
    label_ = new QLabel(panel);
    label_->setObjectName("coveragePrediction");
    label_->setToolTip(tr("Predicted before the snapshot, by the snapshot's own shadow stage on a 128 x 128 grid"));
    panel->addBesideRequest(check_);
    panel->addBesideRequest(label_);
    connect(model_, &RequestModel::changed, this, &CoverageController::schedule);
    connect(model_, &RequestModel::sceneChanged, this, &CoverageController::schedule);
    connect(check_, &QCheckBox::toggled, this, [this] { showOverlay(); });
    connect(&watcher_, &QFutureWatcher<CoveragePrediction>::finished, this, &CoverageController::finished);
    schedule();
}

CoverageController::~CoverageController()
{
    if (cancel_) cancel_->stop = true;
    watcher_.waitForFinished(); // the job holds the scene; let it stop (it polls per ray)
}

void CoverageController::schedule()
{
    // The prediction reads the patch, the limits, the plan-view and shadow parameters: a
    // workbench edit of a later stage (incidence, far shore, blur, noise, gain) changes none of
    // them, and re-predicting would take the cores from the re-run it is waiting for.
    SnapshotRequest seen = model_->request();
    seen.params.incidence = {};
    seen.params.brightening = {};
    seen.params.farShore = {};
    seen.params.blur = {};
    seen.params.noise = {};
    seen.params.gain = {};
    seen.seed = 0;
    seen.mode.clear();
    seen.preset.clear();
    const std::string key = std::to_string(reinterpret_cast<std::uintptr_t>(model_->scene().get())) + " " +
                            std::to_string(panel_->mapView()->viewport().metresPerPixel()) + requestToJson(seen).dump();
    if (key == predictionKey_ && model_->scene()) return;
    predictionKey_ = key;
    if (watcher_.isRunning()) {
        pending_ = true;
        if (cancel_) cancel_->stop = true; // the newest request runs next
        return;
    }
    start();
}

void CoverageController::start()
{
    pending_ = false;
    const auto scene = model_->scene();
    if (!scene) {
        label_->clear();
        panel_->mapView()->setLayer(ui::kCoverageLayer, nullptr);
        last_ = {};
        return;
    }
    const SnapshotRequest req = model_->request();
    // At the map's resolution: one cell per screen pixel over the disc, 256..1024 cells.
    const double mpp = panel_->mapView()->viewport().metresPerPixel();
    const double radiusNmi = std::min(40.0, req.limits.maxRangeNmi);
    const int cells = std::clamp(static_cast<int>(std::ceil(2 * nmiToM(radiusNmi) / std::max(mpp, 1.0) / 64)) * 64, 256, 1024);
    const std::string key = coverageKey(req, scene.get(), cells);
    std::shared_ptr<const Coverage> reuse = key == lastCoverageKey_ ? last_.coverage : nullptr;
    runningCoverageKey_ = key;
    cancel_ = std::make_shared<Cancel>();
    auto cancel = cancel_;
    // The previous prediction stays, greyed, until the new one is in (no flicker while dragging).
    if (label_->text().isEmpty()) label_->setText(tr("Predicting..."));
    label_->setEnabled(false);
    watcher_.setFuture(QtConcurrent::run(&pool_, [scene, req, reuse, cells, radiusNmi, cancel]() -> CoveragePrediction {
        lowerThisThreadPriority(); // the GUI thread first (BackgroundJobs.h)
        lowerOpenCvWorkerPriority();
        const auto t0 = std::chrono::steady_clock::now();
        CoveragePrediction out;
        try {
            out = predictPatch(*scene, req);
            if (cancel->stop) return out;
            if (reuse) {
                out.coverage = reuse;
            } else {
                CoverageRequest cr;
                cr.ownship = req.patch.ownship.position;
                cr.altFt = req.patch.ownship.altFt;
                cr.radiusNmi = radiusNmi;
                cr.cells = cells;
                cr.curvature = req.params.shadow.curvature;
                cr.kFactor = req.params.shadow.kFactor;
                out.coverage = std::make_shared<const Coverage>(computeCoverage(*scene, cr, cancel.get()));
            }
        } catch (const Cancelled&) {
            out.coverage = nullptr;
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }));
}

void CoverageController::finished()
{
    QElapsedTimer tt;
    tt.start();
    const CoveragePrediction r = watcher_.result();
    ++finishedJobs_;
    if (pending_) { // superseded: run the newest request
        start();
        return;
    }
    if (!r.error.isEmpty()) {
        label_->setText(tr("No prediction: %1").arg(r.error));
    } else if (r.patchShadowFraction >= 0) {
        const QLocale loc;
        label_->setText(tr("Predicted shadow %1 % of the patch; depression %2 / %3 / %4 deg (near / centre / far)")
                            .arg(loc.toString(100 * r.patchShadowFraction, 'f', 0), loc.toString(r.depressionNearDeg, 'f', 2),
                                 loc.toString(r.depressionCentreDeg, 'f', 2), loc.toString(r.depressionFarDeg, 'f', 2)));
    }
    label_->setEnabled(true);
    last_ = r;
    if (r.coverage) lastCoverageKey_ = runningCoverageKey_;
    showOverlay();
    if (qEnvironmentVariableIsSet("SARSNAP_DEBUG_COVERAGE")) qInfo("coverage finished slot %lld ms (job %.0f ms)", tt.elapsed(), r.ms);
    emit updated();
}

void CoverageController::showOverlay()
{
    if (check_->isChecked() && last_.coverage)
        panel_->mapView()->setLayer(ui::kCoverageLayer, std::make_shared<const ui::CoverageOverlay>(last_.coverage));
    else panel_->mapView()->setLayer(ui::kCoverageLayer, nullptr);
}

} // namespace sarsnap::app
