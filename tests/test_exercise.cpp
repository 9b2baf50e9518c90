// Exercise files and results (sim_core exercise/, sarsnap-cli exercise): refusals that name the
// field, a written file read back equal, results appended to CSV and JSON lines read back equal,
// percentiles against hand-computed order statistics, answers that survive a killed writer, and
// `exercise render` giving the same image bytes as `snapshot` of the same request.
#include "TestSupport.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "exercise/Exercise.h"
#include "exercise/ExerciseResults.h"
#include "scene/DefaultScene.h"
#include "scene/Scene.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QtTest>

#include <csignal>
#include <cstdio>
#include <fstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

/// A trial on the default scene with its default request and one target at the patch centre.
Json goodExercise()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest r;
    r.scene = {"default", "", {}};
    r.patch.center = scene->defaults().patchCenter;
    r.patch.scaleNmi = scene->defaults().scaleNmi;
    r.patch.grid = 256;
    r.patch.ownship = scene->defaults().ownship;
    Json req = requestToJson(r);
    req.erase("params"); // the preset's parameters
    return {{"exercise", "test exercise"},
            {"trials",
             Json::array({{{"name", "town"},
                           {"request", req},
                           {"targets",
                            Json::array({{{"name", "patch centre"}, {"lat", r.patch.center.latDeg}, {"lon", r.patch.center.lonDeg}}})}}})}};
}

QString refusal(const Json& j)
{
    try {
        exerciseFromJson(j, "ex.json");
    } catch (const InputError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

TrialResult result(int i)
{
    TrialResult r;
    r.trainee = i % 2 ? "alice" : "bob, jr.";
    r.exercise = "test exercise";
    r.trial = "town";
    r.target = "the \"north\" end";
    r.truth = {47.05, -40.02};
    r.answer = {47.05 + i * 1e-5, -40.02};
    r.errorM = 1.1 * i;
    r.errorPx = 0.1 * i;
    r.timeS = 2.5 + i;
    r.gainSlope = 1.5;
    r.gainIntercept = 10;
    r.zoom = 2;
    r.paramsHash = "0123456789abcdef";
    r.utc = "2026-12-13T10:00:00Z";
    return r;
}

} // namespace

class TestExercise : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { installGdalErrorHandler(); }
    void readsAndWritesBack();
    void refusalsNameTheField();
    void resultsRoundTrip();
    void percentiles();
    void resultsSurviveAKilledWriter();
    void renderGivesTheSnapshotsBytes();
};

void TestExercise::readsAndWritesBack()
{
    const Exercise e = exerciseFromJson(goodExercise(), "ex.json");
    QCOMPARE(e.trials.size(), std::size_t(1));
    QCOMPARE(e.trials[0].targets.size(), std::size_t(1));
    const std::string dir = tempDir("exercise_rw");
    writeExerciseFile(e, dir + "/ex.json");
    const Exercise back = readExerciseFile(dir + "/ex.json");
    QCOMPARE(back.name, e.name);
    QCOMPARE(requestHash(back.trials[0].request), requestHash(e.trials[0].request));
    QCOMPARE(back.trials[0].targets[0].position.latDeg, e.trials[0].targets[0].position.latDeg);
    QCOMPARE(QDir(QString::fromStdString(dir)).entryList(QDir::Files | QDir::Hidden).size(), 1); // no temporaries left
}

void TestExercise::refusalsNameTheField()
{
    QVERIFY(refusal(goodExercise()).isEmpty());
    Json j = goodExercise();
    j["trials"][0].erase("targets");
    QVERIFY2(refusal(j).contains("trials[0] (town).targets") && refusal(j).contains("missing target"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["targets"][0].erase("lon");
    QVERIFY2(refusal(j).contains("targets[0]") && refusal(j).contains("lon"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["targets"][0]["lat"] = j["trials"][0]["targets"][0]["lat"].get<double>() + 0.1; // 6 nmi north
    QVERIFY2(refusal(j).contains("targets[0] (patch centre)") && refusal(j).contains("outside the patch"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["request"]["scene"] = "no_such_scene.json";
    QVERIFY2(refusal(j).contains("request.scene") && refusal(j).contains("unknown scene"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["request"]["patch"]["grid"] = 5;
    QVERIFY2(refusal(j).contains("trials[0] (town).request") && refusal(j).contains("grid"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["correlation"] = 3;
    QVERIFY2(refusal(j).contains("correlation"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["correlation"] = "visual";
    QVERIFY(refusal(j).isEmpty());
    j = goodExercise();
    j["trials"].push_back(j["trials"][0]);
    QVERIFY2(refusal(j).contains("trials[1].name") && refusal(j).contains("unique"), qPrintable(refusal(j)));
    j = goodExercise();
    j["trials"][0]["targetz"] = 1;
    QVERIFY2(refusal(j).contains("trials[0].targetz") && refusal(j).contains("unknown field"), qPrintable(refusal(j)));
}

void TestExercise::resultsRoundTrip()
{
    const std::string dir = tempDir("exercise_results");
    const std::string csv = dir + "/r.csv", jl = dir + "/r.jsonl";
    for (int i = 1; i <= 3; ++i) appendResult(result(i), csv, jl);
    for (const std::string& path : {csv, jl}) {
        const auto back = readResults(path);
        QCOMPARE(back.size(), std::size_t(3));
        for (int i = 1; i <= 3; ++i) {
            const TrialResult& b = back[i - 1];
            const TrialResult r = result(i);
            QCOMPARE(b.trainee, r.trainee);
            QCOMPARE(b.target, r.target);
            QCOMPARE(b.answer.latDeg, r.answer.latDeg);
            QCOMPARE(b.errorM, r.errorM);
            QCOMPARE(b.timeS, r.timeS);
            QCOMPARE(b.paramsHash, r.paramsHash);
        }
    }
    const QByteArray text = fileBytes(QString::fromStdString(csv));
    QVERIFY(text.startsWith(QByteArray::fromStdString(resultsCsvHeader()) + "\n"));
    QCOMPARE(text.count('\n'), 4);
    // A mangled line is refused naming the file and the line.
    {
        std::ofstream(dir + "/bad.jsonl") << "{\"trainee\": \"x\"}\n";
    }
    try {
        readResults(dir + "/bad.jsonl");
        QFAIL("a line without its fields was read");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("line 1"), e.what());
    }
}

void TestExercise::percentiles()
{
    // Order statistics by hand: 1 2 3 4 -> median 2.5, p90 at position 2.7 -> 3.7.
    QCOMPARE(percentile({4, 1, 3, 2}, 50), 2.5);
    QVERIFY(std::abs(percentile({4, 1, 3, 2}, 90) - 3.7) < 1e-12);
    QCOMPARE(percentile({7}, 90), 7.0);
    std::vector<TrialResult> rs;
    for (int i = 1; i <= 4; ++i) rs.push_back(result(i)); // alice: 1, 3; bob: 2, 4
    const auto by = summarizeByTrainee(rs);
    QCOMPARE(by.size(), std::size_t(2));
    QCOMPARE(by[0].key, std::string("alice"));
    QCOMPARE(by[0].answers, 2);
    QVERIFY(std::abs(by[0].medianErrorM - 2.2) < 1e-12); // (1.1 + 3.3) / 2
    QVERIFY(std::abs(by[0].p90ErrorM - (1.1 + 0.9 * 2.2)) < 1e-12);
    const auto trials = summarizeByTrial(rs);
    QCOMPARE(trials.size(), std::size_t(1));
    QVERIFY(std::abs(trials[0].medianTimeS - 5.0) < 1e-12); // times 3.5 4.5 5.5 6.5
}

void TestExercise::resultsSurviveAKilledWriter()
{
    // A child process appends answers as fast as it can and prints each one once confirmed; it
    // is killed (SIGKILL) in the middle. Both files must then read whole and hold every answer
    // the child confirmed (and at most the one in progress more).
    const QString dir = QString::fromStdString(tempDir("exercise_kill"));
    QProcess child;
    child.setProcessChannelMode(QProcess::SeparateChannels);
    child.start(QCoreApplication::applicationFilePath(), {"--append-loop", dir});
    QVERIFY(child.waitForStarted(30000));
    int confirmed = 0;
    QByteArray out;
    while (confirmed < 40 && child.waitForReadyRead(30000)) {
        out += child.readAllStandardOutput();
        confirmed = out.count('\n');
    }
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    child.waitForFinished(30000);
    out += child.readAllStandardOutput();
    confirmed = out.count('\n');
    QVERIFY2(confirmed >= 40, "the child confirmed answers before it was killed");
    for (const QString name : {"r.csv", "r.jsonl"}) {
        const auto back = readResults((dir + "/" + name).toStdString());
        QVERIFY2(static_cast<int>(back.size()) >= confirmed && static_cast<int>(back.size()) <= confirmed + 1,
                 qPrintable(QString("%1: %2 answers read, %3 confirmed").arg(name).arg(back.size()).arg(confirmed)));
        for (std::size_t i = 0; i < back.size(); ++i) QCOMPARE(back[i].timeS, result(static_cast<int>(i) + 1).timeS);
    }
}

void TestExercise::renderGivesTheSnapshotsBytes()
{
    const QString cli = qEnvironmentVariable("SARSNAP_CLI");
    QVERIFY(!cli.isEmpty());
    const std::string dir = tempDir("exercise_render");
    const Json ex = goodExercise();
    {
        std::ofstream(dir + "/ex.json") << ex.dump(2);
    }
    {
        std::ofstream(dir + "/req.json") << ex["trials"][0]["request"].dump(2);
    }
    const QString d = QString::fromStdString(dir);
    QString log;
    QCOMPARE(runProcess(cli, {"exercise", "check", d + "/ex.json"}, &log), 0);
    QVERIFY2(log.contains("1 trials"), qPrintable(log));
    QCOMPARE(runProcess(cli, {"exercise", "render", d + "/ex.json", "--out", d + "/out"}, &log), 0);
    QCOMPARE(runProcess(cli, {"snapshot", "--params", d + "/req.json", "--out", d + "/snap"}, &log), 0);
    const QByteArray rendered = fileBytes(d + "/out/01_town.png"), direct = fileBytes(d + "/snap.png");
    QVERIFY(!rendered.isEmpty());
    QCOMPARE(QCryptographicHash::hash(rendered, QCryptographicHash::Sha256), QCryptographicHash::hash(direct, QCryptographicHash::Sha256));
    const Json index = readJsonFile(dir + "/out/index.json");
    QCOMPARE(index["trials"][0]["targets"][0]["row"].get<double>(), 128.0); // the patch centre is the grid's centre
    // A bad file is refused naming the field, and nothing is rendered.
    Json bad = ex;
    bad["trials"][0].erase("targets");
    {
        std::ofstream(dir + "/bad.json") << bad.dump(2);
    }
    QVERIFY(runProcess(cli, {"exercise", "render", d + "/bad.json", "--out", d + "/out2"}, &log) != 0);
    QVERIFY2(log.contains("targets") && log.contains("missing target"), qPrintable(log));
    QVERIFY(!QFileInfo::exists(d + "/out2/01_town.png"));
    // Scores of a results file.
    for (int i = 1; i <= 4; ++i) appendResult(result(i), "", dir + "/r.jsonl");
    QCOMPARE(runProcess(cli, {"exercise", "score", d + "/r.jsonl"}, &log), 0);
    QVERIFY2(log.contains("alice") && log.contains("test exercise / town") && log.contains("4 answers"), qPrintable(log));
}

int main(int argc, char** argv)
{
    if (argc == 3 && std::string(argv[1]) == "--append-loop") {
        // The killed writer of resultsSurviveAKilledWriter.
        for (int i = 1;; ++i) {
            appendResult(result(i), std::string(argv[2]) + "/r.csv", std::string(argv[2]) + "/r.jsonl");
            std::printf("%d\n", i);
            std::fflush(stdout);
        }
    }
    QCoreApplication app(argc, argv);
    TestExercise t;
    return QTest::qExec(&t, argc, argv);
}
#include "test_exercise.moc"
