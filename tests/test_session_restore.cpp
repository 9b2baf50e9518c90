// Nothing lost: the session is autosaved after every change and restored after a
// crash. A child process (this executable with --work) opens the default scene, makes three
// snapshots and then keeps changing the request, so the autosave is being rewritten when it is
// killed with SIGKILL; the file must still be whole, and a second child (--restore) starting
// exactly as main() does (app/Startup) must come back with the scene, the request, the history
// (re-made on recall with the same image bytes) and a clean mark once it exits normally. Also:
// a corrupt autosave never stops the start, and the history's memory budget lets old layers go
// and re-makes them byte for byte.
#include "ExerciseController.h"
#include "MainWindow.h"
#include "panels/ExercisePanel.h"
#include "panels/HistoryModel.h"
#include "panels/HistoryPanel.h"
#include "RequestModel.h"
#include "SessionAutosave.h"
#include "SnapshotController.h"
#include "Startup.h"
#include "TestSupport.h"

#include <QApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTest>
#include <QTextStream>

#include <nlohmann/json.hpp>

#include <iostream>

using namespace sarsnap;

namespace {

constexpr int kWaitMs = 120000;

QString imageHash(const core::Snapshot& s)
{
    const QByteArray bytes(reinterpret_cast<const char*>(s.image.data), static_cast<qsizetype>(s.image.total() * s.image.elemSize()));
    return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
}

bool snapshot(app::MainWindow& w)
{
    QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
    w.requestSnapshot();
    return shown.wait(kWaitMs);
}

/// Child: the session that will be killed. Prints "READY <json>" once its three snapshots are
/// autosaved, then rewrites the autosave without pause until it is killed.
int runWork()
{
    app::MainWindow w;
    w.show();
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    app::startSession(w, {}, false);
    if (!loaded.wait(kWaitMs)) return 2;
    app::RequestModel* m = w.model();
    m->setGrid(256);
    m->setAltitude(12000);
    m->setRangeBearing(15, 30);
    nlohmann::json hashes = nlohmann::json::array();
    if (!snapshot(w)) return 3;
    hashes.push_back(imageHash(*w.currentSnapshot()).toStdString());
    m->setSeed(7); // a variant of the same geometry
    if (!snapshot(w)) return 3;
    hashes.push_back(imageHash(*w.currentSnapshot()).toStdString());
    m->setRangeBearing(18, 40); // a second geometry
    if (!snapshot(w)) return 3;
    hashes.push_back(imageHash(*w.currentSnapshot()).toStdString());
    // An exercise being written, never saved: one trial with its target, one without yet.
    app::ExerciseController* ex = w.exercisePanel()->controller();
    ex->setName("Harbour approach");
    const int t0 = ex->recordTrial("town from the south-west");
    if (t0 < 0) return 4;
    const core::LatLon centre = m->request().patch.center;
    if (!ex->addTarget(t0, "town centre", centre).isEmpty()) return 4;
    if (ex->recordTrial("second pass") < 0) return 4;
    QTest::qWait(50); // the coalesced write
    w.autosave()->flush();
    const nlohmann::json ready{{"request", core::requestToJson(m->request())},
                               {"hashes", hashes},
                               {"writes", w.autosave()->writes()},
                               {"target", {centre.latDeg, centre.lonDeg}},
                               {"resultsBase", ex->resultsBase().toStdString()}};
    std::cout << "READY " << ready.dump() << std::endl;
    for (int i = 0;; ++i) {
        m->setHeading(i % 2 ? 10.0 : 20.0);
        w.autosave()->writeNow();
        QCoreApplication::processEvents();
    }
}

/// Child: the next start. Prints "RESTORED <json>" with what came back and the image bytes of
/// the first history entry re-made, then closes the window normally.
int runRestore()
{
    app::MainWindow w;
    w.show();
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    const QString err = app::startSession(w, {}, false);
    if (!loaded.wait(kWaitMs)) return 2;
    app::HistoryModel* h = w.historyPanel()->model();
    nlohmann::json entries = nlohmann::json::array();
    for (int r = 0; r < h->rowCount(); ++r) {
        nlohmann::json vs = nlohmann::json::array();
        for (const auto& v : h->entry(r).variants) vs.push_back({{"held", v.snapshot != nullptr}, {"seed", v.request.seed}});
        entries.push_back({{"number", h->entry(r).number}, {"variants", vs}});
    }
    const app::ExerciseController* ex = w.exercisePanel()->controller();
    nlohmann::json trials = nlohmann::json::array();
    for (const auto& t : ex->exercise().trials) {
        nlohmann::json targets = nlohmann::json::array();
        for (const auto& g : t.targets) targets.push_back({g.name, g.position.latDeg, g.position.lonDeg});
        trials.push_back({{"name", t.name}, {"targets", targets}, {"request", core::requestToJson(t.request)}});
    }
    nlohmann::json out{{"request", core::requestToJson(w.model()->request())},
                       {"history", entries},
                       {"error", err.toStdString()},
                       {"exercise",
                        {{"name", ex->exercise().name},
                         {"file", ex->file().toStdString()},
                         {"resultsBase", ex->resultsBase().toStdString()},
                         {"trials", trials}}}};
    // Recall the first entry's first variant: not held, so it is re-made.
    QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
    emit w.historyPanel()->recallRequested(0, 0);
    if (!shown.wait(kWaitMs)) return 3;
    out["remade"] = imageHash(*w.currentSnapshot()).toStdString();
    out["heldAfter"] = h->variant(0, 0).snapshot != nullptr;
    w.close();
    std::cout << "RESTORED " << out.dump() << std::endl;
    return 0;
}

} // namespace

class TestSessionRestore : public QObject {
    Q_OBJECT
private:
    QString dir_;
    QProcessEnvironment childEnv(const QString& autosave) const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("SARSNAP_AUTOSAVE", autosave);
        env.insert("XDG_CONFIG_HOME", dir_ + "/config"); // no last request: the autosave is what restores
        env.insert("QT_QPA_PLATFORM", "offscreen");
        return env;
    }
    /// Runs this executable in `mode` until it prints `tag`; returns the JSON after it.
    nlohmann::json runChild(QProcess& p, const QString& mode, const QString& autosave, const QString& tag)
    {
        p.setProcessEnvironment(childEnv(autosave));
        p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        p.start(QCoreApplication::applicationFilePath(), {mode});
        if (!p.waitForStarted(10000)) return {};
        QByteArray out;
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < kWaitMs) {
            p.waitForReadyRead(200);
            out += p.readAllStandardOutput();
            const qsizetype at = out.indexOf(tag.toUtf8() + ' ');
            const qsizetype end = at >= 0 ? out.indexOf('\n', at) : -1;
            if (end > at) return nlohmann::json::parse(out.mid(at + tag.size() + 1, end - at - tag.size() - 1).toStdString());
            if (p.state() == QProcess::NotRunning) break;
        }
        qWarning() << "child output:" << out << "exit" << p.exitCode();
        return {};
    }

private slots:
    void initTestCase() { dir_ = QString::fromStdString(test::tempDir("session_restore")); }

    void killedSessionComesBack()
    {
        const QString autosave = dir_ + "/autosave.json";
        QProcess work;
        const nlohmann::json ready = runChild(work, "--work", autosave, "READY");
        QVERIFY2(!ready.is_null(), "the working child never got its three snapshots autosaved");
        QVERIFY(ready["writes"].get<int>() >= 3);
        QTest::qWait(300); // it is rewriting the file now
        work.kill();       // SIGKILL: no clean-up runs
        QVERIFY(work.waitForFinished(10000));
        QCOMPARE(work.exitStatus(), QProcess::CrashExit);

        // The file is whole and says the session did not end cleanly.
        QString err;
        const auto crashed = app::SessionAutosave::readCrashed(autosave, &err);
        QVERIFY2(crashed, qPrintable("no crashed session read back: " + err));
        QCOMPARE(static_cast<int>(crashed->history.size()), 2);
        QCOMPARE(static_cast<int>(crashed->history[0].variants.size()), 2);
        QCOMPARE(static_cast<int>(crashed->history[1].variants.size()), 1);
        const double heading = crashed->request.patch.ownship.headingDeg;
        QVERIFY2(heading == 10.0 || heading == 20.0, qPrintable(QString::number(heading)));

        QProcess restore;
        const nlohmann::json back = runChild(restore, "--restore", autosave, "RESTORED");
        QVERIFY2(!back.is_null(), "the restarted child did not restore");
        QVERIFY(restore.waitForFinished(30000));
        QCOMPARE(restore.exitCode(), 0);
        QCOMPARE(QString::fromStdString(back["error"].get<std::string>()), QString());
        // The request as it was at the kill (the heading the file held), the rest as made.
        nlohmann::json expected = ready["request"];
        expected["ownship"]["headingDeg"] = heading;
        QCOMPARE(QString::fromStdString(back["request"].dump()), QString::fromStdString(expected.dump()));
        const auto& hist = back["history"];
        QCOMPARE(static_cast<int>(hist.size()), 2);
        QCOMPARE(hist[0]["number"].get<int>(), 1);
        QCOMPARE(hist[1]["number"].get<int>(), 2);
        QCOMPARE(static_cast<int>(hist[0]["variants"].size()), 2);
        QCOMPARE(hist[0]["variants"][1]["seed"].get<int>(), 7);
        QVERIFY(!hist[0]["variants"][0]["held"].get<bool>()); // restored as a request
        // Re-made on recall: the same bytes as before the crash, and held again.
        QCOMPARE(QString::fromStdString(back["remade"].get<std::string>()), QString::fromStdString(ready["hashes"][0].get<std::string>()));
        QVERIFY(back["heldAfter"].get<bool>());
        // The unsaved exercise is back as it was being written: both trials (the second still
        // without a target), the target's position, and the same results files for its answers.
        const auto& ex = back["exercise"];
        QCOMPARE(QString::fromStdString(ex["name"].get<std::string>()), QString("Harbour approach"));
        QCOMPARE(QString::fromStdString(ex["file"].get<std::string>()), QString());
        QCOMPARE(ex["resultsBase"].dump(), ready["resultsBase"].dump());
        QCOMPARE(static_cast<int>(ex["trials"].size()), 2);
        QCOMPARE(QString::fromStdString(ex["trials"][0]["name"].get<std::string>()), QString("town from the south-west"));
        QCOMPARE(static_cast<int>(ex["trials"][0]["targets"].size()), 1);
        QCOMPARE(ex["trials"][0]["targets"][0][1].get<double>(), ready["target"][0].get<double>());
        QCOMPARE(ex["trials"][0]["targets"][0][2].get<double>(), ready["target"][1].get<double>());
        QCOMPARE(static_cast<int>(ex["trials"][1]["targets"].size()), 0);
        // The trial's request is the one recorded (before the heading changes that followed).
        QCOMPARE(ex["trials"][0]["request"]["patch"].dump(), ready["request"]["patch"].dump());
        // A normal exit marks the file clean: the next start restores nothing.
        QVERIFY(QFile::exists(autosave));
        QVERIFY(!app::SessionAutosave::readCrashed(autosave, &err));
        QCOMPARE(err, QString());
    }

    void corruptAutosaveNeverStopsTheStart_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::newRow("truncated") << QByteArray("{\"format\":\"sarsnap-autosave\",\"version\":1,\"clean\":false,\"requ");
        QTest::newRow("not ours") << QByteArray("{\"hello\":1}");
        QTest::newRow("bad request") << QByteArray("{\"format\":\"sarsnap-autosave\",\"clean\":false,\"request\":{\"grid\":\"big\"}}");
        QTest::newRow("binary") << QByteArray("\x00\xff\x13garbage", 10);
    }
    void corruptAutosaveNeverStopsTheStart()
    {
        QFETCH(QByteArray, content);
        const QString path = dir_ + "/corrupt.json";
        QFile::remove(path + ".corrupt");
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(content);
        }
        QString err;
        QVERIFY(!app::SessionAutosave::readCrashed(path, &err));
        QVERIFY2(err.contains(path) && err.contains(".corrupt"), qPrintable(err));
        QVERIFY(!QFile::exists(path));
        QVERIFY(QFile::exists(path + ".corrupt")); // kept for the user, not deleted
    }

    void historyBudgetLetsGoAndRemakes()
    {
        app::MainWindow w;
        w.show();
        QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
        w.openScene("default");
        QVERIFY(loaded.wait(kWaitMs));
        app::HistoryModel* h = w.historyPanel()->model();
        app::RequestModel* m = w.model();
        m->setGrid(256);
        // Room for two 256 x 256 snapshots' layers.
        const double one = app::SnapshotController::estimate(m->request()).bytes;
        h->setBudgetBytes(2.5 * one);
        QStringList hashes;
        for (int i = 0; i < 4; ++i) {
            QVERIFY(m->setRangeBearing(12 + i, 20 + 5 * i));
            QVERIFY(snapshot(w));
            hashes << imageHash(*w.currentSnapshot());
            QVERIFY2(h->heldBytes() <= 2.5 * one, qPrintable(QString::number(h->heldBytes() / one)));
        }
        QCOMPARE(h->rowCount(), 4);
        QVERIFY(!h->variant(0, 0).snapshot); // the oldest let go
        QVERIFY(!h->variant(1, 0).snapshot);
        QVERIFY(h->variant(3, 0).snapshot);
        QVERIFY(h->data(h->index(0), Qt::ToolTipRole).toString().contains("re-makes"));
        // Recalling a let-go entry re-makes it: the same bytes, held again, nothing added.
        QSignalSpy shown(&w, &app::MainWindow::snapshotShown);
        emit w.historyPanel()->recallRequested(0, 0);
        QVERIFY(shown.wait(kWaitMs));
        QCOMPARE(imageHash(*w.currentSnapshot()), hashes[0]);
        QVERIFY(h->variant(0, 0).snapshot);
        QCOMPARE(h->rowCount(), 4);
        QVERIFY(h->heldBytes() <= 2.5 * one);
    }
};

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName("sarsnap");
    QApplication::setOrganizationName("sarsnap");
    if (argc > 1 && QByteArray(argv[1]) == "--work") return runWork();
    if (argc > 1 && QByteArray(argv[1]) == "--restore") return runRestore();
    TestSessionRestore t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_session_restore.moc"
