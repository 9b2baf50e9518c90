// Cancellation inside the long stages: a 4096 x 4096 `reference` snapshot stopped while its plan
// view is being built and while its radial shadow sweep runs does end, with Cancelled, inside
// the stage that was running, and the pipeline that was cancelled then makes the same bytes as a
// fresh one (nothing half-cached). The time from the stop to the end is printed, not asserted: a
// wall-clock bound fails on a loaded machine and proves nothing on a fast one. The 100 ms bound
// is held by `sarsnap-cli bench`, which prints the median latency beside it.
#include "TestSupport.h"

#include "base/Progress.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"

#include <QElapsedTimer>
#include <QTest>

#include <atomic>
#include <mutex>
#include <string>

using namespace sarsnap::core;

namespace {

/// Asks to stop as soon as the pipeline reports a percentage inside (from, to): that is, from
/// inside the stage that owns that band, not at a stage boundary. With `atStart`, as soon as that
/// stage is named instead: before its first row (the plan view's lattice, its allocations).
class StopInside : public Progress {
public:
    StopInside(double from, double to, const char* atStart = nullptr) : from_(from), to_(to), atStart_(atStart) {}
    void update(double percent) const override
    {
        if (!atStart_ && percent > from_ && percent < to_) stopNow(percent);
    }
    bool isCancelRequested() const override { return stop_; }
    void stage(const char* name) const override
    {
        {
            std::lock_guard lock(m_);
            last_ = name;
        }
        if (atStart_ && std::string(name) == atStart_) stopNow(from_);
    }
    qint64 msSinceStop() const
    {
        std::lock_guard lock(m_);
        return timer_.isValid() ? timer_.elapsed() : -1;
    }
    double stoppedAt() const { return at_; }
    std::string lastStage() const
    {
        std::lock_guard lock(m_);
        return last_;
    }

private:
    void stopNow(double percent) const
    {
        if (stop_.exchange(true)) return;
        std::lock_guard lock(m_);
        timer_.start();
        at_ = percent;
    }
    double from_, to_;
    const char* atStart_;
    mutable std::atomic<bool> stop_{false};
    mutable std::mutex m_;
    mutable QElapsedTimer timer_;
    mutable double at_ = 0;
    mutable std::string last_;
};

SnapshotRequest bigReference(const Scene& scene)
{
    SnapshotRequest r;
    r.patch.center = scene.defaults().patchCenter;
    r.patch.ownship = scene.defaults().ownship;
    r.patch.scaleNmi = 2.6;
    // SARSNAP_CANCEL_GRID: a smaller grid for ThreadSanitizer (packaging/sanitize.sh), at whose
    // speed the 4096 reference (an 8192 supersampled pass included) outlasts Qt Test's watchdog.
    r.patch.grid = qEnvironmentVariableIsSet("SARSNAP_CANCEL_GRID") ? qEnvironmentVariableIntValue("SARSNAP_CANCEL_GRID") : 4096;
    r.fidelity = Fidelity::Reference;
    applyFidelity(r.fidelity, r.params);
    return r;
}

} // namespace

class TestCancellation : public QObject {
    Q_OBJECT
private slots:
    void cancelInsideTheStage_data();
    void cancelInsideTheStage();
    void cancelledPipelineStillMakesTheSameBytes();
};

void TestCancellation::cancelInsideTheStage_data()
{
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::addColumn<QString>("stage");
    QTest::addColumn<bool>("atStart");
    // The pipeline's bands: plan view 5..30 %, shadows 30..60 %.
    QTest::newRow("plan view") << 5.5 << 29.5 << "planView" << false;
    // Before the plan view's first row: its geodesic lattice and its 470 MB of per-pixel
    // coordinates being zero-filled, which a stop must not wait for.
    QTest::newRow("plan view start") << 5.0 << 5.0 << "planView" << true;
    QTest::newRow("radial shadows") << 30.5 << 59.5 << "shadows" << false;
}

void TestCancellation::cancelInsideTheStage()
{
    QFETCH(double, from);
    QFETCH(double, to);
    QFETCH(QString, stage);
    QFETCH(bool, atStart);
    const auto scene = Scene::load(SceneRef{"default", "", {}});
    SnapshotPipeline pipe(scene);
    const std::string stageName = stage.toStdString();
    const StopInside stop(from, to, atStart ? stageName.c_str() : nullptr);
    bool cancelled = false;
    try {
        pipe.run(bigReference(*scene), &stop);
    } catch (const Cancelled&) {
        cancelled = true;
    }
    const qint64 ms = stop.msSinceStop();
    QVERIFY2(cancelled, "the run finished although a stop was asked for");
    QCOMPARE(QString::fromStdString(stop.lastStage()), stage);
    QVERIFY2(ms >= 0, "the run was cancelled without the stop having been asked for");
    // The figure, for the log only (the bound is the bench's: sarsnap-cli bench).
    qInfo("%s: stop asked at %.1f %%, the run ended %lld ms later", qPrintable(stage), stop.stoppedAt(), ms);
}

void TestCancellation::cancelledPipelineStillMakesTheSameBytes()
{
    const auto scene = Scene::load(SceneRef{"default", "", {}});
    SnapshotRequest small = bigReference(*scene);
    small.patch.grid = 256;
    SnapshotPipeline pipe(scene);
    // Cancel a run of the same geometry inside its shadows: the plan view is then cached, the
    // shadows must not be.
    const StopInside stop(30.5, 59.5);
    QVERIFY_THROWS_EXCEPTION(Cancelled, pipe.run(small, &stop));
    const Snapshot again = pipe.run(small);
    const Snapshot fresh = SnapshotPipeline(scene).run(small);
    QCOMPARE(cv::norm(again.image, fresh.image, cv::NORM_INF), 0.0);
    QCOMPARE(cv::norm(again.shadows->mask, fresh.shadows->mask, cv::NORM_INF), 0.0);
}

QTEST_GUILESS_MAIN(TestCancellation)
#include "test_cancellation.moc"
