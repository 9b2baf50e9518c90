// The workstation under a thousand rapid cycles: request, cancel, parameter change,
// noise re-run, gain drag and layer switch, with scene opens (the default scene and, where
// ../shared/data has it, Monaco's DEM with its OpenStreetMap features) in between, in the real
// window. Checked: no crash, no deadlock (the window comes back to idle every 25 cycles and the
// last request completes), and resident memory after the soak within a stated bound of the
// memory after the first cycle. Measured and printed, not asserted (timings are figures, not
// test conditions): the longest the GUI thread went without running its event loop, and where.
//
// SARSNAP_SOAK_CYCLES sets the number of cycles (default 1000).
#include "base/Memory.h"
#include "MainWindow.h"
#include "panels/HistoryModel.h"
#include "panels/HistoryPanel.h"
#include "panels/SarPanel.h"
#include "RequestModel.h"
#include "SnapshotController.h"
#include "TestSupport.h"

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <random>

using namespace sarsnap;

namespace {

/// Resident set size in MiB (/proc/self/status VmRSS).
double rssMiB()
{
    QFile f("/proc/self/status");
    if (!f.open(QIODevice::ReadOnly)) return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').front().toDouble() / 1024.0;
    return -1;
}

/// Watches the GUI thread: a 2 ms timer notes the longest gap between its ticks (the time the
/// event loop was not running), and which action was under way then.
class StallMonitor : public QObject {
public:
    StallMonitor()
    {
        timer_.setTimerType(Qt::PreciseTimer);
        timer_.setInterval(2);
        connect(&timer_, &QTimer::timeout, this, [this] { tick(); });
        clock_.start();
        last_ = clock_.nsecsElapsed();
        timer_.start();
    }
    void setAction(const char* a)
    {
        tick();
        action_ = a;
    }
    /// Runs one of the test's own direct calls into the window and notes its duration by name.
    template <class F> void timed(const char* name, F&& f)
    {
        setAction(name);
        QElapsedTimer t;
        t.start();
        f();
        const double ms = t.nsecsElapsed() / 1e6;
        if (ms > callWorstMs_) {
            callWorstMs_ = ms;
            callWorst_ = name;
        }
    }
    double worstCallMs() const { return callWorstMs_; }
    const char* worstCall() const { return callWorst_; }
    double worstMs() const { return worst_ / 1e6; }
    const char* worstAction() const { return worstAction_; }
    int over(double ms) const
    {
        return static_cast<int>(std::count_if(gaps_.begin(), gaps_.end(), [ms](qint64 g) { return g > ms * 1e6; }));
    }

private:
    void tick()
    {
        const qint64 now = clock_.nsecsElapsed(), gap = now - last_;
        last_ = now;
        if (gap > 16'000'000) gaps_.push_back(gap);
        if (gap > worst_) {
            worst_ = gap;
            worstAction_ = action_;
        }
    }
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = 0, worst_ = 0;
    std::vector<qint64> gaps_;
    const char* action_ = "start";
    double callWorstMs_ = 0;
    const char* callWorst_ = "";
    const char* worstAction_ = "";
};

/// Times every event the GUI thread delivers (outermost deliveries only): wall time and this
/// thread's CPU time, so work done on the GUI thread can be told from the thread waiting for a
/// core while workers run (the machine has two).
class TimedApp : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override
    {
        if (depth_++ > 0) {
            const bool r = QApplication::notify(receiver, event);
            --depth_;
            return r;
        }
        timespec c0{}, c1{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
        QElapsedTimer t;
        t.start();
        const bool r = QApplication::notify(receiver, event);
        const double wallMs = t.nsecsElapsed() / 1e6;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
        const double cpuMs = (c1.tv_sec - c0.tv_sec) * 1e3 + (c1.tv_nsec - c0.tv_nsec) / 1e6;
        --depth_;
        if (cpuMs > worstCpuMs) {
            worstCpuMs = cpuMs;
            worstWallMs = wallMs;
            worstWhat = QString("%1 to %2 '%3'").arg(int(event->type())).arg(receiver->metaObject()->className(), receiver->objectName());
        }
        if (cpuMs > 50) ++cpuOver50;
        return r;
    }
    double worstCpuMs = 0, worstWallMs = 0;
    int cpuOver50 = 0;
    QString worstWhat;

private:
    int depth_ = 0;
};

int cycles()
{
    bool ok = false;
    const int n = qEnvironmentVariableIntValue("SARSNAP_SOAK_CYCLES", &ok);
    return ok && n > 0 ? n : 1000;
}

} // namespace

class TestSoakGui : public QObject {
    Q_OBJECT
private slots:
    void thousandCycles()
    {
        app::MainWindow w;
        w.resize(1400, 900);
        w.show();
        // The history keeps at most this much of layers (the workstation's default is 1 GiB);
        // smaller here so the memory bound below says something in a short run.
        constexpr double kHistoryMiB = 256;
        w.historyPanel()->model()->setBudgetBytes(kHistoryMiB * 1024 * 1024);
        QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
        w.openScene("default");
        QVERIFY(loaded.wait(120000));

        std::vector<core::SceneRef> scenes{{"default", "", {}}};
        const QString data = test::sharedDataDir();
        if (!data.isEmpty() && QFileInfo::exists(data + "/monaco/N43E007.hgt.zip"))
            scenes.push_back({"", (data + "/monaco/N43E007.hgt.zip").toStdString(), {(data + "/monaco/monaco.osm.gz").toStdString()}});
        else qInfo("Monaco (../shared/data/monaco) absent: scene opens alternate the default scene only");

        auto idle = [&w] { return !w.controller()->busy() && w.scene(); };
        StallMonitor mon;
        std::mt19937 rng(14);
        auto pick = [&rng](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
        const int grids[] = {128, 256, 512, 1024};
        const double scales[] = {0.65, 1.3, 2.6};
        const core::Fidelity presets[] = {core::Fidelity::Report1989, core::Fidelity::Fast, core::Fidelity::Default,
                                          core::Fidelity::Reference};
        app::SarPanel* sar = w.sarPanel();
        const int n = cycles();
        double rssFirst = 0;
        int opens = 0, refusals = 0;
        QSignalSpy failed(&w, &app::MainWindow::snapshotFailed);
        QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
        for (int c = 0; c < n; ++c) {
            app::RequestModel* m = w.model();
            mon.timed("parameter change", [&] {
                switch (pick(5)) {
                case 0: m->setGrid(grids[pick(4)]); break;
                case 1: m->setRangeBearing(6 + pick(30), pick(360)); break;
                case 2: m->setAltitude(3000 + 1000 * pick(28)); break;
                case 3: m->setScale(scales[pick(3)]); break;
                default: {
                    // The reference preset only at small grids: it is the slow accurate one.
                    const core::Fidelity f = presets[pick(4)];
                    if (f != core::Fidelity::Reference || m->request().patch.grid <= 256) m->setFidelity(f);
                }
                }
            });
            mon.timed("request", [&] { w.requestSnapshot(); });
            mon.setAction("event loop after request");
            QTest::qWait(pick(16));
            switch (pick(3)) {
            case 0: mon.timed("cancel", [&] { w.cancelSnapshot(); }); break;
            case 1: mon.timed("noise re-run", [&] { sar->seedSpin()->setValue(1 + pick(1000)); }); break;
            default: break;
            }
            QSlider* gain = sar->gainSlider();
            const int from = gain->value();
            for (int k = 1; k <= 5; ++k) {
                mon.timed("gain drag",
                          [&] { gain->setValue(std::clamp(from + (pick(2) ? 7 : -7) * k, gain->minimum(), gain->maximum())); });
                mon.setAction("event loop in gain drag");
                QTest::qWait(1);
            }
            mon.timed("layer switch", [&] { sar->layerCombo()->setCurrentIndex(pick(sar->layerCombo()->count())); });
            if (c % 100 == 50) mon.timed("scene open", [&] { w.openScene(scenes[static_cast<std::size_t>(opens++) % scenes.size()]); });
            mon.setAction("event loop");
            QTest::qWait(1 + pick(10));
            if (c % 25 == 0) {
                mon.setAction("waiting for idle");
                QTRY_VERIFY_WITH_TIMEOUT(idle(), 60000); // a deadlock fails here
            }
            if (c == 0) rssFirst = rssMiB();
        }
        refusals = failed.count();
        // The last request completes: the pipeline, the controller and the window still work.
        QTRY_VERIFY_WITH_TIMEOUT(idle(), 60000);
        w.model()->setGrid(256);
        w.model()->setRangeBearing(20, 10);
        shown.clear();
        w.requestSnapshot();
        QVERIFY(shown.wait(60000));
        QVERIFY(w.currentSnapshot());
        const double rssEnd = rssMiB();
        std::printf("soak: %d cycles, %d scene opens, %d snapshots shown at the end-check, %d refused; history %d entries, "
                    "%.0f MiB of layers held\n",
                    n, opens, static_cast<int>(shown.count()), refusals, w.historyPanel()->model()->rowCount(),
                    w.historyPanel()->model()->heldBytes() / 1048576.0);
        std::printf("soak: GUI thread's longest stall %.1f ms (during '%s'); stalls over 16 ms: %d, over 33 ms: %d, over 50 ms: %d\n",
                    mon.worstMs(), mon.worstAction(), mon.over(16), mon.over(33), mon.over(50));
        std::printf("soak: the test's costliest direct call into the window: %.1f ms ('%s')\n", mon.worstCallMs(), mon.worstCall());
        auto* app = static_cast<TimedApp*>(QCoreApplication::instance());
        std::printf("soak: the GUI thread's costliest event: %.1f ms of its CPU (%.1f ms wall), event type %s; events over 50 ms "
                    "of GUI-thread CPU: %d\n",
                    app->worstCpuMs, app->worstWallMs, qPrintable(app->worstWhat), app->cpuOver50);
        std::printf("soak: resident memory %.0f MiB after the first cycle, %.0f MiB after the soak (+%.0f MiB)\n", rssFirst, rssEnd,
                    rssEnd - rssFirst);
        std::fflush(stdout);
        // Stated bound: the history's layer budget, one pipeline's cached stage layers at the
        // largest grid used (1024: about 230 MiB at the reference preset's 223 B/px, the
        // default's 51 B/px), and the freed heap the workstation keeps on purpose
        // (base/Memory.h; at most what the largest snapshot freed, about 230 MiB).
        constexpr double kBoundMiB = kHistoryMiB + 230 + 230;
        QVERIFY2(rssEnd - rssFirst <= kBoundMiB,
                 qPrintable(QString("resident memory grew by %1 MiB (bound %2)").arg(rssEnd - rssFirst).arg(kBoundMiB)));
    }
};

int main(int argc, char** argv)
{
    core::retainLayerMemory(); // as main() does: the workstation's own allocator settings
    TimedApp app(argc, argv);
    QApplication::setApplicationName("sarsnap-soak");
    TestSoakGui t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_soak_gui.moc"
