#include "SnapshotController.h"

#include "BackgroundJobs.h"


#include <algorithm>
#include <cmath>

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

QString SnapshotController::stageName(int percent)
{
    if (percent < 5) return tr("geometry");
    if (percent < 30) return tr("plan view");
    if (percent < 60) return tr("shadows");
    if (percent < 80) return tr("incidence");
    if (percent < 100) return tr("blur and noise");
    return tr("done");
}

SnapshotController::Estimate SnapshotController::estimate(const core::SnapshotRequest& r)
{
    // README "Speed against error", default scene at 20 nmi: total ms and bytes per pixel at
    // grids 256, 1024 and 4096 for report1989, fast, default, reference.
    static const double grids[3] = {256, 1024, 4096};
    static const double ms[4][3] = {{6.8, 57.3, 924.5}, {8.9, 65.3, 1011.5}, {11.5, 96.2, 1408.8}, {25.6, 238.7, 10053.7}};
    static const double bpp[4][3] = {{57, 55, 55}, {57, 55, 55}, {57, 51, 51}, {235, 223, 223}};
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

void SnapshotController::start(const core::SnapshotRequest& request)
{
    progress_.cancel = false;
    progress_.percent = 0;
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
