#pragma once
// The instructor's look before asking: the radar coverage from the current ownship and altitude
// on the map (widgets/CoverageOverlay), and beside the Request button the predicted fraction of
// the patch in shadow and its depression angles. Both are computed off the GUI thread
// (QtConcurrent + QFutureWatcher) whenever the request changes: the coverage only when the
// ownship, its altitude or the scene changed (at the map's resolution, up to 1024 cells over the
// 80-nmi disc), the patch prediction by the snapshot's own plan view and shadow stages on a
// 128 x 128 grid with the request's fidelity. A change while a job runs cancels it and the newest
// request runs next; the GUI thread never waits.
#include "patch/Coverage.h"
#include "sar/SnapshotRequest.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QLabel;

namespace sarsnap::core {
class Scene;
}

namespace sarsnap::app {

class RequestModel;
class RequestPanel;

/// What the worker hands back (by value).
struct CoveragePrediction {
    std::shared_ptr<const core::Coverage> coverage; ///< null when the job was cancelled or failed
    double patchShadowFraction = -1;                ///< of the patch's pixels, 0..1 (-1: none)
    double depressionNearDeg = 0, depressionCentreDeg = 0, depressionFarDeg = 0;
    double ms = 0;
    QString error;
};

/// The patch prediction alone (used by the worker and the tests): `request` on `scene` at
/// `grid` pixels, the request's plan-view and shadow parameters.
CoveragePrediction predictPatch(const core::Scene& scene, const core::SnapshotRequest& request, int grid = 128);

class CoverageController : public QObject {
    Q_OBJECT
public:
    /// Adds its controls (a "Coverage" check box and the prediction line) beside the panel's
    /// Request button and draws on the panel's map.
    CoverageController(RequestModel* model, RequestPanel* panel, QObject* parent = nullptr);
    ~CoverageController() override;

    QLabel* predictionLabel() const { return label_; }
    QCheckBox* coverageCheck() const { return check_; }
    bool busy() const { return watcher_.isRunning(); }
    /// The last finished result (coverage of the current ownship, once it is ready).
    const CoveragePrediction& last() const { return last_; }
    /// Jobs finished (for tests).
    int jobsFinished() const { return finishedJobs_; }

signals:
    void updated();

private:
    void schedule();
    void start();
    void finished();
    void showOverlay();

    RequestModel* model_;
    RequestPanel* panel_;
    QLabel* label_ = nullptr;
    QCheckBox* check_ = nullptr;
    QThreadPool pool_; ///< its own thread: never queued behind, or ahead of, the snapshot's jobs
    QFutureWatcher<CoveragePrediction> watcher_;
    struct Cancel;
    std::shared_ptr<Cancel> cancel_;
    bool pending_ = false;
    CoveragePrediction last_;
    std::string lastCoverageKey_, runningCoverageKey_;
    std::string predictionKey_; ///< the request as the prediction sees it (no late-stage effects)
    int finishedJobs_ = 0;
};

} // namespace sarsnap::app
