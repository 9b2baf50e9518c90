#include "SnapshotController.h"

#include "BackgroundJobs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

namespace sarsnap::app {

SnapshotController::SnapshotController(QObject* parent) : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Result>::finished, this, &SnapshotController::onDone);
}

SnapshotController::~SnapshotController()
{
    progress_.cancel = true;
    watcher_.waitForFinished();
}

QString SnapshotController::setScene(std::shared_ptr<const core::Scene> scene)
{
    // Never waits for the running snapshot (that would block the GUI thread for as long as its
    // current stage takes): it is cancelled, keeps its own reference to the old pipeline, and
    // its result is dropped when it arrives because the scene generation has moved on.
    cancel();
    ++sceneGeneration_;
    pipeline_.reset();
    if (!scene) return {};
    try {
        pipeline_ = std::make_shared<core::SnapshotPipeline>(std::move(scene));
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

void SnapshotController::request(const core::SnapshotRequest& request)
{
    if (!pipeline_) {
        emit failed(tr("No scene is loaded."));
        return;
    }
    if (busy()) {
        pending_ = request; // starts when the running one has stopped
        progress_.cancel = true;
        return;
    }
    start(request);
}

void SnapshotController::cancel()
{
    pending_.reset();
    if (busy()) {
        progress_.cancel = true;
        emit cancelling();
    }
}

QString SnapshotController::currentStage() const
{
    const char* s = progress_.stageName.load();
    return stageLabel(s ? s : "geometry");
}

QString SnapshotController::stageLabel(const std::string& stage)
{
    static const std::map<std::string, const char*> labels = {
        {"geometry", QT_TR_NOOP("geometry")},
        {"terrainMesh", QT_TR_NOOP("terrain mesh")},
        {"planView", QT_TR_NOOP("plan view")},
        {"shadows", QT_TR_NOOP("shadows")},
        {"intrapatchSweep", QT_TR_NOOP("intrapatch sweep")},
        {"incidence", QT_TR_NOOP("incidence")},
        {"blur", QT_TR_NOOP("blur")},
        {"noise", QT_TR_NOOP("noise")},
        {"brightening", QT_TR_NOOP("brightening")},
        {"farShore", QT_TR_NOOP("far shore")},
        {"sensorSurface", QT_TR_NOOP("sensor surface")},
        {"sunShadows", QT_TR_NOOP("sun shadows")},
        {"visual", QT_TR_NOOP("visual view")},
        {"thermalTables", QT_TR_NOOP("thermal tables")},
        {"ir", QT_TR_NOOP("infrared view")},
    };
    const auto it = labels.find(stage);
    return it == labels.end() ? QString::fromStdString(stage) : tr(it->second);
}

SnapshotController::Estimate SnapshotController::benchEstimate(const core::SnapshotRequest& r)
{
    // The bench's figures (docs/performance.md): default scene at 20 nmi, total ms and bytes per
    // pixel at grids 256, 1024 and 4096 for report1989, fast, default, reference. Copied here
    // because the installed GUI has no bench files.
    static const double grids[3] = {256, 1024, 4096};
    // test_requestmodel checks them against docs/bench/bench_rows.csv and bench_4096_rows.csv.
    static const double ms[4][3] = {{2.3, 21.2, 358.6}, {4.0, 26.0, 399.9}, {3.0, 21.3, 325.3}, {7.2, 81.4, 3483.6}};
    static const double bpp[4][3] = {{64, 68, 86}, {64, 36, 82}, {60, 36, 78}, {141, 160, 233}};
    const int f = static_cast<int>(r.fidelity);
    const double n = std::max(1, r.patch.grid);
    // Linear in log(ms) over log(grid), extrapolated from the nearest pair.
    const int i = n <= grids[1] ? 0 : 1;
    const double t = (std::log(n) - std::log(grids[i])) / (std::log(grids[i + 1]) - std::log(grids[i]));
    Estimate e;
    e.ms = std::exp(std::log(ms[f][i]) + t * (std::log(ms[f][i + 1]) - std::log(ms[f][i])));
    e.bytes = n * n * (bpp[f][i] + std::clamp(t, 0.0, 1.0) * (bpp[f][i + 1] - bpp[f][i]));
    return e;
}

namespace {

/// This workstation against the bench: per preset, the geometric running mean of measured full
/// runs over the bench's estimate for them (1 before any). Process-wide: it describes the
/// machine, not one window.
struct Calibration {
    std::mutex m;
    std::array<double, 4> logFactor{};
    std::array<int, 4> runs{};
    bool warm = false; ///< the process's first full run has been seen (and left out)
};

Calibration& calibration()
{
    static Calibration c;
    return c;
}

} // namespace

SnapshotController::Estimate SnapshotController::estimate(const core::SnapshotRequest& r)
{
    Estimate e = benchEstimate(r);
    e.ms *= calibrationFactor(r.fidelity);
    return e;
}

double SnapshotController::calibrationFactor(core::Fidelity fidelity)
{
    Calibration& c = calibration();
    std::lock_guard lock(c.m);
    return std::exp(c.logFactor[static_cast<std::size_t>(fidelity)]);
}

void SnapshotController::recordRun(const core::Snapshot& s)
{
    // Only a run that built its plan view counts: a late-stage re-run (gain, noise, blur) reuses
    // the early stages and says nothing about what a new snapshot costs.
    const bool full =
        std::any_of(s.timings.begin(), s.timings.end(), [](const core::StageTiming& t) { return t.stage == "planView" && !t.cached; });
    const double bench = benchEstimate(s.request).ms;
    if (!full || !(s.totalMs > 0) || !(bench > 0)) return;
    Calibration& c = calibration();
    std::lock_guard lock(c.m);
    // The process's first full run pays one-time costs (lazy initialisation, and the first
    // touch of every layer's pages): it can take ten times a warm run and would set the
    // estimate that far off the bench. It does not count.
    if (!c.warm) {
        c.warm = true;
        return;
    }
    const auto f = static_cast<std::size_t>(s.request.fidelity);
    // The first counted run sets it; later ones move it a quarter of the way (a machine whose load
    // changes is followed within a few snapshots, one slow run does not swing it).
    const double x = std::log(s.totalMs / bench);
    c.logFactor[f] = c.runs[f] == 0 ? x : c.logFactor[f] + 0.25 * (x - c.logFactor[f]);
    ++c.runs[f];
}

void SnapshotController::resetCalibration()
{
    Calibration& c = calibration();
    std::lock_guard lock(c.m);
    c.logFactor = {};
    c.runs = {};
    c.warm = false;
}

void SnapshotController::start(const core::SnapshotRequest& request)
{
    progress_.cancel = false;
    progress_.percent = 0;
    progress_.stageName = nullptr;
    running_ = true;
    auto pipeline = pipeline_;
    const core::Progress* prog = &progress_;
    runGeneration_ = sceneGeneration_;
    watcher_.setFuture(runInBackground([pipeline, request, prog] {
        Result r;
        try {
            r.snapshot = std::make_shared<const core::Snapshot>(pipeline->run(request, prog));
        } catch (const core::Cancelled&) {
            r.cancelled = true;
        } catch (const std::exception& e) {
            r.error = QString::fromStdString(e.what());
        }
        return r;
    }));
    emit started();
}

void SnapshotController::onDone()
{
    const Result r = watcher_.result();
    running_ = false;
    if (r.snapshot) recordRun(*r.snapshot); // whether shown or not, it measured this workstation
    if (runGeneration_ != sceneGeneration_) {
        // A run on a scene that has since been replaced: its result belongs to nothing shown.
        emit cancelled();
        if (pending_) {
            const core::SnapshotRequest next = *pending_;
            pending_.reset();
            start(next);
        }
        return;
    }
    if (pending_) {
        // A newer request superseded this one: whatever it produced is stale.
        const core::SnapshotRequest next = *pending_;
        pending_.reset();
        if (r.snapshot) ++runs_;
        emit cancelled();
        start(next);
        return;
    }
    if (r.cancelled) {
        emit cancelled();
    } else if (!r.error.isEmpty()) {
        emit failed(r.error);
    } else {
        ++runs_;
        emit finished(r.snapshot);
    }
}

} // namespace sarsnap::app
