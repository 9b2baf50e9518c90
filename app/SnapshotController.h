#pragma once
// Runs snapshots off the GUI thread (QtConcurrent + QFutureWatcher) on one SnapshotPipeline per
// scene, so late-stage changes re-run only their stages. One run at a time: a new request
// cancels the running one and starts when it has stopped. Progress and cancellation go through
// sim_core's Qt-free Progress interface; widgets are touched only on the GUI thread. The stage
// being run is named from the percentages the pipeline reports (geometry below 5, the plan view
// 5..30 and the shadows 30..60 per row and per ray, incidence to 80, blur and noise to 100);
// heavy requests are estimated
// before they start from the bench figures (docs/performance.md), scaled by what this workstation's own
// full runs took (estimate, recordRun).
#include "BackgroundJobs.h"
#include "sar/SnapshotPipeline.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>

namespace sarsnap::app {

class SnapshotController : public QObject {
    Q_OBJECT
public:
    explicit SnapshotController(QObject* parent = nullptr);
    ~SnapshotController() override;

    /// The scene to simulate (nullptr: none). Returns at once: a running snapshot of the old
    /// scene is cancelled and its result dropped; a request made meanwhile starts when it has
    /// stopped. Returns the error when no pipeline could be made for the scene (the radar mode
    /// table unreadable), empty on success.
    QString setScene(std::shared_ptr<const core::Scene> scene);
    /// Starts `request` (cancelling a running one first).
    void request(const core::SnapshotRequest& request);
    /// Asks the running snapshot to stop; cancelling() is emitted at once, cancelled() when it
    /// has stopped.
    void cancel();
    /// True from start until its result has been handled on this thread. Not
    /// watcher_.isRunning(): that turns false as soon as the worker returns, before onDone runs,
    /// and a request starting in that gap made setFuture drop the finished result while an
    /// older pending request stayed queued and then ran last (the image showed stale parameters).
    bool busy() const { return running_; }
    bool isCancelling() const { return busy() && progress_.cancel.load() && !pending_; }
    /// Percent done of the running snapshot (0..100).
    int progress() const { return progress_.percent.load(); }
    /// Pipeline runs completed (for tests: a gain change must not add one).
    int runsCompleted() const { return runs_; }
    /// The stage running at `percent` ("plan view", "shadows", ...), translated.
    /// The running stage for the progress bar, from the pipeline's own Progress::stage.
    QString currentStage() const;
    /// A pipeline stage's name ("planView") as the progress bar shows it ("plan view").
    static QString stageLabel(const std::string& stage);

    /// What a request costs: milliseconds and bytes of layers.
    struct Estimate {
        double ms = 0;
        double bytes = 0;
    };
    /// From the bench (docs/performance.md: default scene, 20 nmi, two cores), interpolated in grid size.
    static Estimate benchEstimate(const core::SnapshotRequest& request);
    /// On this workstation: the bench's time scaled by calibrationFactor for the request's
    /// preset, learned from the snapshots this process has run (recordRun); bytes as the bench.
    static Estimate estimate(const core::SnapshotRequest& request);
    /// Measured over the bench for full runs of a preset (1 before any run of it).
    static double calibrationFactor(core::Fidelity fidelity);
    /// Takes a finished snapshot's total time into the calibration (full runs only: a run that
    /// reused its plan view is a late-stage re-run; the process's first full run, cold, is left
    /// out). Called by the controller for every result.
    static void recordRun(const core::Snapshot& snapshot);
    static void resetCalibration(); ///< for tests

signals:
    void started();
    void finished(std::shared_ptr<const sarsnap::core::Snapshot> snapshot);
    void failed(const QString& message);
    void cancelled();
    void cancelling();

private:
    struct Result {
        std::shared_ptr<const core::Snapshot> snapshot;
        QString error;
        bool cancelled = false;
    };
    void start(const core::SnapshotRequest& request);
    void onDone();

    std::shared_ptr<core::SnapshotPipeline> pipeline_;
    QFutureWatcher<Result> watcher_;
    AtomicProgress progress_;
    std::optional<core::SnapshotRequest> pending_;
    int runs_ = 0;
    bool running_ = false;
    int sceneGeneration_ = 0; ///< bumped by setScene
    int runGeneration_ = 0;   ///< the generation the running snapshot belongs to
};

} // namespace sarsnap::app
