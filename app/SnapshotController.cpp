#include "SnapshotController.h"

#include <QtConcurrent/QtConcurrentRun>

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

void SnapshotController::setScene(std::shared_ptr<const core::Scene> scene)
{
    cancel();
    watcher_.waitForFinished();
    pending_.reset();
    pipeline_ = scene ? std::make_shared<core::SnapshotPipeline>(std::move(scene)) : nullptr;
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
    if (busy()) progress_.cancel = true;
}

void SnapshotController::start(const core::SnapshotRequest& request)
{
    progress_.cancel = false;
    progress_.percent = 0;
    auto pipeline = pipeline_;
    const core::Progress* prog = &progress_;
    watcher_.setFuture(QtConcurrent::run([pipeline, request, prog] {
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
