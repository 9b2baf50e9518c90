// Batch runs (sim_core/batch, sarsnap-cli batch / batch-report): shard arithmetic, the generator's
// order against a committed list, done-records and resuming after a kill or a half-written job,
// bad job lines failing alone with the line and field named, the report, and that a batch writes
// the very bytes of separate `snapshot` calls.
#include "TestSupport.h"

#include "base/Error.h"
#include "batch/BatchJob.h"
#include "batch/BatchReport.h"
#include "batch/DoneRecord.h"
#include "batch/JobGenerator.h"
#include "batch/LocalityOrder.h"
#include "batch/Shard.h"

#include <gdal.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run cli(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(), const QString& workingDir = {})
{
    QProcess p;
    p.setProcessEnvironment(env);
    if (!workingDir.isEmpty()) p.setWorkingDirectory(workingDir);
    p.start(qEnvironmentVariable("SARSNAP_CLI"), args);
    Run r;
    if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeText(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

/// n jobs on the default scene at grid `grid`, varied in scale, seed and ownship bearing so no
/// two are alike (the ownship placement is the scene's default, shifted by the patch offset).
QByteArray jobLines(int n, int grid)
{
    QByteArray t;
    for (int i = 0; i < n; ++i)
        t += QString(R"({"id": "j%1", "scene": "default", "patch": {"grid": %2, "scaleNmi": %3, "lat": %4}, "seed": %5})")
                 .arg(i, 3, 10, QChar('0'))
                 .arg(grid)
                 .arg(i % 2 ? 1.3 : 2.6)
                 .arg(47.05 + 0.004 * (i % 5), 0, 'f', 3)
                 .arg(i + 1)
                 .toUtf8() +
             "\n";
    return t;
}

/// The done-records of DIR, id -> bytes.
std::map<QString, QByteArray> records(const QString& dir)
{
    std::map<QString, QByteArray> r;
    for (const QString& id : QDir(dir).entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        if (QFileInfo::exists(dir + "/" + id + "/done.json")) r[id] = readAll(dir + "/" + id + "/done.json");
    return r;
}

QString repoFile(const QString& rel) { return QStringLiteral(SARSNAP_SOURCE_DIR) + "/" + rel; }

} // namespace

class TestBatch : public QObject {
    Q_OBJECT
private slots:
    void shardArithmetic();
    void shardFromEnvironment();
    void shardOnTheCommandLine();
    void generatorOrderIsStable();
    void generatorOrderIsTheDocumentedProduct();
    void generatorRefusesBadSpecs();
    void localityOrderKeepsShards();
    void runsInTerrainOrderWithinItsShard();
    void vrtMosaicScene();
    void batchMatchesSeparateSnapshots();
    void rerunSkipsDoneAndRedoesHalfWritten();
    void killedRunResumes();
    void badLinesFailAloneAndNameLineAndField();
    void report();
};

void TestBatch::shardArithmetic()
{
    // Every job in exactly one shard, for job lists shorter and longer than N.
    for (std::size_t n = 1; n <= 17; ++n)
        for (std::size_t jobs : {std::size_t(0), std::size_t(1), n - 1, n, n + 1, std::size_t(200), std::size_t(1009)}) {
            std::vector<int> owners(jobs, 0);
            std::size_t largest = 0, smallest = jobs;
            for (std::size_t k = 0; k < n; ++k) {
                const Shard s = parseShard(std::to_string(k) + "/" + std::to_string(n));
                QCOMPARE(s.index, k);
                QCOMPARE(s.count, n);
                std::size_t mine = 0;
                for (std::size_t j = 0; j < jobs; ++j)
                    if (s.contains(j)) {
                        ++owners[j];
                        ++mine;
                    }
                largest = std::max(largest, mine);
                smallest = std::min(smallest, mine);
            }
            for (std::size_t j = 0; j < jobs; ++j)
                QVERIFY2(owners[j] == 1, qPrintable(QString("job %1 of %2, N=%3: %4 shards").arg(j).arg(jobs).arg(n).arg(owners[j])));
            QVERIFY(largest - smallest <= 1); // balanced to one job
        }
    for (const char* bad : {"", "3", "1/0", "4/4", "-1/4", "a/b", "1/4/2", " 1/4", "1.5/4", "0/99999999"}) {
        try {
            parseShard(bad);
            QFAIL(qPrintable(QString("accepted '%1'").arg(bad)));
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains("--shard"), e.what());
        }
    }
}

void TestBatch::shardFromEnvironment()
{
    auto env = [](std::map<std::string, std::string> vars) {
        return [vars = std::move(vars)](const char* n) -> const char* {
            const auto it = vars.find(n);
            return it == vars.end() ? nullptr : it->second.c_str();
        };
    };
    QVERIFY(!sarsnap::core::shardFromEnvironment(env({})));
    auto s = sarsnap::core::shardFromEnvironment(env({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
    QVERIFY(s && s->index == 2 && s->count == 4);
    // --array=1-4: the first task is shard 0.
    s = sarsnap::core::shardFromEnvironment(
        env({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}}));
    QVERIFY(s && s->index == 0 && s->count == 4);
    // --array=0-6:2 is 4 tasks 0, 2, 4, 6.
    s = sarsnap::core::shardFromEnvironment(env(
        {{"SLURM_ARRAY_TASK_ID", "6"}, {"SLURM_ARRAY_TASK_COUNT", "4"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_STEP", "2"}}));
    QVERIFY(s && s->index == 3 && s->count == 4);
    s = sarsnap::core::shardFromEnvironment(env({{"JOB_COMPLETION_INDEX", "0"}, {"SARSNAP_SHARD_COUNT", "3"}}));
    QVERIFY(s && s->index == 0 && s->count == 3);
    const std::vector<std::pair<std::map<std::string, std::string>, QString>> bad = {
        {{{"SLURM_ARRAY_TASK_ID", "2"}}, "SLURM_ARRAY_TASK_COUNT"},
        {{{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, "SLURM_ARRAY_TASK_ID"},
        {{{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, "0..3"},
        {{{"JOB_COMPLETION_INDEX", "1"}}, "SARSNAP_SHARD_COUNT"},
    };
    for (const auto& [vars, named] : bad) {
        try {
            sarsnap::core::shardFromEnvironment(env(vars));
            QFAIL("accepted a bad environment");
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains(named), e.what());
        }
    }
}

void TestBatch::shardOnTheCommandLine()
{
    // The CLI's --list for a few N (the arithmetic for every N = 1..17 is shardArithmetic's; a
    // process start can cost half a second), odd N by --shard, even N through Slurm's
    // variables: each job exactly once.
    const QString dir = QString::fromStdString(tempDir("batch_shard_cli"));
    const QString jobs = dir + "/jobs.jsonl";
    writeText(jobs, jobLines(23, 128));
    for (int n : {1, 2, 3, 4, 17}) {
        std::map<QString, int> seen;
        for (int k = 0; k < n; ++k) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            QStringList args = {"batch", jobs, "--list"};
            if (n % 2) {
                args << "--shard" << QString("%1/%2").arg(k).arg(n);
            } else { // even N through Slurm's variables, 1-based like --array=1-N
                env.insert("SLURM_ARRAY_TASK_ID", QString::number(k + 1));
                env.insert("SLURM_ARRAY_TASK_MIN", "1");
                env.insert("SLURM_ARRAY_TASK_COUNT", QString::number(n));
            }
            const Run r = cli(args, env);
            QCOMPARE(r.code, 0);
            for (const QString& line : r.out.split('\n', Qt::SkipEmptyParts)) {
                const QStringList f = line.split(' ');
                QCOMPARE(f[0].toInt() % n, k);
                ++seen[f[1]];
            }
        }
        QCOMPARE(int(seen.size()), 23);
        for (const auto& [id, count] : seen) QCOMPARE(count, 1);
    }
    const Run bad = cli({"batch", jobs, "--list", "--shard", "5/5"});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("--shard") && bad.err.contains("0..4"), qPrintable(bad.err));
}

void TestBatch::generatorOrderIsStable()
{
    // The committed expansion (tests/batch/generator_expected.txt) is the contract: a change of
    // order would move finished jobs to other ids and shards.
    const auto jobs = readJobsFile(repoFile("tests/batch/generator_spec.json").toStdString());
    const QStringList expected = QString::fromUtf8(readAll(repoFile("tests/batch/generator_expected.txt"))).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(int(jobs.size()), expected.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) QCOMPARE(QString::fromStdString(describeJob(jobs[i])), expected[int(i)]);
    // And the same through the CLI, as a cluster task sees it.
    const Run r = cli({"batch", repoFile("tests/batch/generator_spec.json"), "--list"});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out.split('\n', Qt::SkipEmptyParts), expected);
}

void TestBatch::generatorOrderIsTheDocumentedProduct()
{
    // An independent oracle: the nested loops as the header documents them, written out here.
    const Json spec = Json::parse(R"({"generate": {"scene": "default", "centers": [[47.0, -40.0], [47.2, -39.5]],
        "scalesNmi": [0.65, 2.6], "rangesNmi": [10], "bearingsDeg": [30, 200], "altitudesFt": [3000, 9000],
        "headingsDeg": [15], "modes": ["map", "beacon"], "fidelities": ["fast"], "seeds": [5, 6, 7]}})");
    const auto jobs = generateJobs(spec, "spec.json", "");
    QCOMPARE(int(jobs.size()), 2 * 2 * 1 * 2 * 2 * 1 * 2 * 1 * 3);
    std::size_t i = 0;
    const double lat[] = {47.0, 47.2}, lon[] = {-40.0, -39.5};
    for (int c = 0; c < 2; ++c)
        for (double scale : {0.65, 2.6})
            for (double bearing : {30.0, 200.0})
                for (double alt : {3000.0, 9000.0})
                    for (const char* mode : {"map", "beacon"})
                        for (int seed : {5, 6, 7}) {
                            const auto& g = *jobs[i].generated;
                            QCOMPARE(jobs[i].index, i);
                            QCOMPARE(QString::fromStdString(jobs[i].id), QString("g%1").arg(i, 7, 10, QChar('0')));
                            QCOMPARE(g.latDeg, lat[c]);
                            QCOMPARE(g.lonDeg, lon[c]);
                            QCOMPARE(g.scaleNmi, scale);
                            QCOMPARE(g.bearingDeg, bearing);
                            QCOMPARE(g.altFt, alt);
                            QCOMPARE(g.headingDeg, 15.0);
                            QCOMPARE(QString::fromStdString(g.mode), QString(mode));
                            QCOMPARE(g.seed, std::uint64_t(seed));
                            QCOMPARE(jobs[i].request["patch"]["lat"].get<double>(), lat[c]);
                            ++i;
                        }
    // Without headingsDeg the ownship flies broadside: bearing + 90.
    const auto broadside = generateJobs(Json::parse(R"({"generate": {"scene": "default", "centers": [[47, -40]],
        "scalesNmi": [1.3], "rangesNmi": [10], "bearingsDeg": [300], "altitudesFt": [3000]}})"),
                                        "s.json", "");
    QCOMPARE(broadside.size(), std::size_t(1));
    QCOMPARE(broadside[0].generated->headingDeg, 30.0);
}

void TestBatch::generatorRefusesBadSpecs()
{
    const std::vector<std::pair<const char*, QString>> bad = {
        {R"({"generate": {"centers": [[47, -40]], "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1]}})", "scene"},
        {R"({"generate": {"scene": "default", "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1]}})", "area"},
        {R"({"generate": {"scene": "default", "centers": [[47, -40]], "scalesNmi": [], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1]}})",
         "generate.scalesNmi"},
        {R"({"generate": {"scene": "default", "centers": [[47]], "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1]}})",
         "generate.centers[0]"},
        {R"({"generate": {"scene": "default", "centers": [[47, -40]], "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1], "sensors": ["sar", "lidar"]}})",
         "generate.sensors[1]"},
        {R"({"generate": {"scene": "default", "centers": [[47, -40]], "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1], "seed": [1]}})",
         "unknown field 'seed'"},
        {R"({"generate": {"scene": "default", "area": {"south": 0, "west": 0, "north": 80, "east": 100, "stepNmi": 0.05}, "scalesNmi": [1], "rangesNmi": [1], "bearingsDeg": [1], "altitudesFt": [1]}})",
         "stepNmi"},
    };
    for (const auto& [text, named] : bad) {
        try {
            generateJobs(Json::parse(text), "spec.json", "");
            QFAIL(qPrintable(QString("accepted %1").arg(text)));
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).startsWith("spec.json") && QString(e.what()).contains(named), e.what());
        }
    }
}

void TestBatch::localityOrderKeepsShards()
{
    // Jobs scattered over four terrain blocks and two scenes: the order groups them by scene and
    // block, is a permutation, and sorting happens within a shard (the runner cuts first).
    std::vector<LocalityKey> keys;
    for (std::size_t i = 0; i < 40; ++i)
        keys.push_back({i % 7 == 0 ? "" : (i % 3 ? "a" : "b"), 47.0 + 0.2 * double(i % 2), -40.0 + 0.2 * double((i / 2) % 2), i});
    const auto order = localityOrder(keys);
    QCOMPARE(order.size(), keys.size());
    QCOMPARE(std::set<std::size_t>(order.begin(), order.end()).size(), keys.size());
    std::set<std::string> groupsSeen;
    std::string group;
    for (std::size_t p = 0; p < order.size(); ++p) {
        const auto& k = keys[order[p]];
        const std::string g =
            k.scene + "/" + std::to_string(std::floor(k.latDeg / 0.125)) + "/" + std::to_string(std::floor(k.lonDeg / 0.125));
        if (g != group) {
            QVERIFY2(!groupsSeen.count(g), qPrintable(QString::fromStdString("block visited twice: " + g)));
            groupsSeen.insert(g);
            group = g;
        }
        if (p > 0 && keys[order[p - 1]].scene.empty()) QVERIFY(k.scene.empty()); // unresolved ones last
    }
}

void TestBatch::runsInTerrainOrderWithinItsShard()
{
    // Lines alternate between two patches 60 km apart; shard 1/2 runs only its own (odd) lines,
    // all of the southern patch's before the northern one's (the done-records' start times).
    const QString dir = QString::fromStdString(tempDir("batch_locality"));
    const QString jobs = dir + "/jobs.jsonl", out = dir + "/out";
    QByteArray t;
    for (int i = 0; i < 12; ++i) {
        const double lat = (i % 2 == (i / 2) % 2) ? 47.05 : 47.55, lon = -40.0 + 0.01 * (i % 3);
        t += QString(R"({"id": "p%1", "scene": "default", "patch": {"lat": %2, "lon": %3, "grid": 128, "scaleNmi": 1.3},)"
                     R"( "ownship": {"lat": %4, "lon": %3, "altFt": 9000, "headingDeg": 90}})")
                 .arg(i, 2, 10, QChar('0'))
                 .arg(lat, 0, 'f', 3)
                 .arg(lon, 0, 'f', 3)
                 .arg(lat - 0.2, 0, 'f', 3)
                 .toUtf8() +
             "\n";
    }
    writeText(jobs, t);
    const Run r = cli({"batch", jobs, "--out", out, "--shard", "1/2"});
    QCOMPARE(r.code, 0);
    std::vector<std::pair<double, DoneRecord>> started;
    for (const auto& [id, bytes] : records(out)) {
        const auto rec = readDoneRecord((out + "/" + id + "/done.json").toStdString());
        QVERIFY(rec && rec->ok);
        QCOMPARE(rec->index % 2, std::size_t(1));
        QCOMPARE(QString::fromStdString(rec->shard), QString("1/2"));
        started.emplace_back(rec->startedUnix, *rec);
    }
    QCOMPARE(int(started.size()), 6);
    std::sort(started.begin(), started.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    QStringList order;
    for (const auto& [when, rec] : started) order << QString::fromStdString(rec.id);
    // Odd lines: p01 (47.55), p03 (47.05), p05 (47.55), p07 (47.05), p09 (47.55), p11 (47.05).
    QCOMPARE(order, QStringList({"p03", "p07", "p11", "p01", "p05", "p09"}));
}

void TestBatch::vrtMosaicScene()
{
    // The terrain as a GDAL VRT of 16 GeoTIFF tiles, named relative to the job file: one scene
    // load for jobs in four tiles, no fallback elevation, and the run in terrain order.
    const QString dir = QString::fromStdString(tempDir("batch_vrt"));
    writeTileMosaic(dir.toStdString(), [](int ty, int tx, int r, int c) { return float(40 + 7 * (ty * 4 + tx) + 0.05 * (r + c)); });
    QByteArray t;
    const double centres[4][2] = {{1.5, 1.5}, {0.5, 0.5}, {1.5, 0.5}, {0.5, 1.5}};
    for (int i = 0; i < 4; ++i)
        t += QString(R"({"id": "v%1", "scene": {"dem": "mosaic.vrt"}, "patch": {"lat": %2, "lon": %3, "grid": 128, "scaleNmi": 1.3},)"
                     R"( "ownship": {"lat": %4, "lon": %3, "altFt": 9000, "headingDeg": 90}})")
                 .arg(i)
                 .arg(centres[i][0])
                 .arg(centres[i][1])
                 .arg(centres[i][0] - 0.15)
                 .toUtf8() +
             "\n";
    writeText(dir + "/jobs.jsonl", t);
    const Run r = cli({"batch", dir + "/jobs.jsonl", "--out", dir + "/out"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("4 done") && r.out.contains("1 scene load;"), qPrintable(r.out + r.err));
    std::vector<std::pair<double, QString>> started;
    for (int i = 0; i < 4; ++i) {
        const auto rec = readDoneRecord((dir + QString("/out/v%1/done.json").arg(i)).toStdString());
        QVERIFY(rec && rec->ok);
        QCOMPARE(rec->fallbackFraction, 0.0);
        started.emplace_back(rec->startedUnix, QString::fromStdString(rec->id));
    }
    std::sort(started.begin(), started.end());
    QStringList order;
    for (const auto& [when, id] : started) order << id;
    QCOMPARE(order, QStringList({"v1", "v3", "v2", "v0"})); // south row west to east, then the north row
    // The same file named another way (relative, from its folder): the same jobs, all skipped.
    const Run again = cli({"batch", "jobs.jsonl", "--out", "out"}, QProcessEnvironment::systemEnvironment(), dir);
    QCOMPARE(again.code, 0);
    QVERIFY2(again.out.contains("0 done, 4 skipped"), qPrintable(again.out + again.err));
}

void TestBatch::batchMatchesSeparateSnapshots()
{
    // The batch's outputs are the bytes `snapshot --params` writes for the same request (the
    // scene cache and stage cache change nothing), and the scene is loaded once.
    const QString dir = QString::fromStdString(tempDir("batch_vs_snapshot"));
    const QByteArray lines = jobLines(5, 128);
    writeText(dir + "/jobs.jsonl", lines);
    const Run r = cli({"batch", dir + "/jobs.jsonl", "--out", dir + "/out"});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("5 done") && r.out.contains("1 scene load;"), qPrintable(r.out));
    int i = 0;
    for (const QByteArray& line : lines.split('\n')) {
        if (line.isEmpty()) continue;
        Json j = Json::parse(line.toStdString());
        const QString id = QString::fromStdString(j["id"].get<std::string>());
        j.erase("id");
        writeText(dir + "/req.json", QByteArray::fromStdString(j.dump()));
        const Run s = cli({"snapshot", "--params", dir + "/req.json", "--out", dir + "/single"});
        QCOMPARE(s.code, 0);
        for (const char* ext : {".png", ".tif"}) {
            const QByteArray a = readAll(dir + "/out/" + id + "/snapshot" + ext), b = readAll(dir + "/single" + ext);
            QVERIFY(!a.isEmpty());
            QVERIFY2(a == b, qPrintable(id + ext + " differs from the separate snapshot"));
        }
        ++i;
    }
    QCOMPARE(i, 5);
}

void TestBatch::rerunSkipsDoneAndRedoesHalfWritten()
{
    const QString dir = QString::fromStdString(tempDir("batch_rerun"));
    const QString jobs = dir + "/jobs.jsonl", out = dir + "/out";
    writeText(jobs, jobLines(6, 128));
    QCOMPARE(cli({"batch", jobs, "--out", out}).code, 0);
    const auto first = records(out);
    QCOMPARE(int(first.size()), 6);
    const QByteArray png2 = readAll(out + "/j002/snapshot.png");
    // j002: outputs written, record missing (killed between the two). j003: killed mid-write,
    // an AtomicFiles temporary left and the image gone. j004: the record is damaged.
    QVERIFY(QFile::remove(out + "/j002/done.json"));
    QVERIFY(QFile::remove(out + "/j003/done.json"));
    QVERIFY(QFile::remove(out + "/j003/snapshot.png"));
    writeText(out + "/j003/.snapshot.part99999.png", "half a png");
    writeText(out + "/j004/done.json", "{\"id\": \"j004\", \"ok\": tr");
    // j005: its record says done, but a file it lists is gone.
    QVERIFY(QFile::remove(out + "/j005/snapshot.tif"));
    const Run r = cli({"batch", jobs, "--out", out});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains("4 done, 2 skipped"), qPrintable(r.out));
    const auto second = records(out);
    QCOMPARE(int(second.size()), 6);
    for (const char* kept : {"j000", "j001"}) QVERIFY2(second.at(kept) == first.at(kept), kept); // not redone: same bytes, same timestamps
    for (const char* redone : {"j002", "j003", "j004", "j005"}) {
        const auto rec = readDoneRecord((out + "/" + redone + "/done.json").toStdString());
        QVERIFY(rec && rec->ok);
        QVERIFY(rec->startedUnix > readDoneRecord((out + "/j001/done.json").toStdString())->finishedUnix);
    }
    QVERIFY(!QFileInfo::exists(out + "/j003/.snapshot.part99999.png"));
    QCOMPARE(readAll(out + "/j002/snapshot.png"), png2); // redone to the same bytes
    QVERIFY(QFileInfo::exists(out + "/j005/snapshot.tif"));
    // A changed request under the same id is redone, the others not.
    QByteArray lines = jobLines(6, 128);
    lines.replace("\"seed\": 2}", "\"seed\": 200}");
    writeText(jobs, lines);
    const Run changed = cli({"batch", jobs, "--out", out});
    QCOMPARE(changed.code, 0);
    QVERIFY2(changed.out.contains("j001 done") && changed.out.contains("1 done, 5 skipped"), qPrintable(changed.out));
}

void TestBatch::killedRunResumes()
{
    // A run killed (SIGKILL, as on preemption) part way: the rerun does only what was not done.
    const QString dir = QString::fromStdString(tempDir("batch_kill"));
    const QString jobs = dir + "/jobs.jsonl", out = dir + "/out";
    writeText(jobs, jobLines(40, 256));
    QProcess p;
    p.start(qEnvironmentVariable("SARSNAP_CLI"), {"batch", jobs, "--out", out, "--threads", "1"});
    QVERIFY(p.waitForStarted());
    QElapsedTimer t;
    t.start();
    while (records(out).size() < 3 && p.state() == QProcess::Running && t.elapsed() < 120000) QTest::qWait(5);
    p.kill();
    p.waitForFinished();
    const auto before = records(out);
    QVERIFY2(before.size() >= 3, "no job finished before the kill");
    if (before.size() == 40) QSKIP("the run finished before it could be killed (machine too fast for 40 jobs)");
    const Run r = cli({"batch", jobs, "--out", out});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(QString("%1 done, %2 skipped").arg(40 - before.size()).arg(before.size())), qPrintable(r.out));
    const auto after = records(out);
    QCOMPARE(int(after.size()), 40);
    for (const auto& [id, bytes] : before) QVERIFY2(after.at(id) == bytes, qPrintable(id + " was redone"));
    const Run report = cli({"batch-report", out});
    QCOMPARE(report.code, 0);
    QVERIFY2(report.err.contains("40 jobs: 40 ok, 0 failed, 0 unfinished"), qPrintable(report.err));
}

void TestBatch::badLinesFailAloneAndNameLineAndField()
{
    const QString dir = QString::fromStdString(tempDir("batch_bad_lines"));
    const QString jobs = dir + "/jobs.jsonl", out = dir + "/out";
    writeText(jobs, R"({"id": "good1", "scene": "default", "patch": {"grid": 128}}
{"id": "typo", "scene": "default", "patch": {"grid": 128, "scaleNm": 1.3}}

{"id": "range", "scene": "default", "patch": {"grid": 128}, "params": {"noise": {"sigma": 1e308}}}
{"id": "good2", "scene": "default", "patch": {"grid": 128}, "seed": 3}
{"scene": "default"}
{"id": "broken", "scene": "default", "patch": {"grid": 128
{"id": "good1", "scene": "default"}
{"id": "noscene", "scene": "missing/scene.json"}
)");
    const Run r = cli({"batch", jobs, "--out", out});
    QCOMPARE(r.code, 4);
    QVERIFY2(r.out.contains("2 done") && r.out.contains("6 failed"), qPrintable(r.out));
    const QString file = QFileInfo(jobs).filePath();
    for (const QString& expected :
         {file + ":2: patch.scaleNm: unknown field (did you mean 'scaleNmi'?)",
          file + ":4: request: params.noise.sigma: 1e+308 is not allowed", file + ":6: id: missing", file + ":7: not valid JSON",
          file + ":8: id: 'good1' is already the id of the job at " + file + ":1", file + ":9: "})
        QVERIFY2(r.err.contains(expected), qPrintable("no '" + expected + "' in:\n" + r.err));
    QVERIFY2(r.err.contains("missing/scene.json"), qPrintable(r.err));
    for (const char* ok : {"good1", "good2"}) QVERIFY(readDoneRecord((out + "/" + ok + "/done.json").toStdString())->ok);
    const auto typo = readDoneRecord((out + "/typo/done.json").toStdString());
    QVERIFY(typo && !typo->ok && QString::fromStdString(typo->error).contains("patch.scaleNm"));
    QVERIFY(!QFileInfo::exists(out + "/typo/snapshot.png"));
    QVERIFY(readDoneRecord((out + "/line-6/done.json").toStdString())); // a line without a usable id still gets a record
}

void TestBatch::report()
{
    const QString dir = QString::fromStdString(tempDir("batch_report"));
    const QString jobs = dir + "/jobs.jsonl", out = dir + "/out";
    QByteArray lines = jobLines(4, 128);
    lines += R"({"id": "bad", "scene": "default", "patch": {"grid": 7}})"
             "\n";
    writeText(jobs, lines);
    QCOMPARE(cli({"batch", jobs, "--out", out}).code, 4);
    QDir().mkpath(out + "/j999"); // a job folder without a record: started, never finished
    const Run r = cli({"batch-report", out, "--csv", dir + "/report.csv"});
    QCOMPARE(r.code, 4);
    QVERIFY2(r.out.contains("6 jobs: 4 ok, 1 failed, 1 unfinished"), qPrintable(r.out));
    QVERIFY2(r.out.contains("failed bad: ") && r.out.contains("patch.grid"), qPrintable(r.out));
    const QStringList rows = QString::fromUtf8(readAll(dir + "/report.csv")).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(rows.size(), 7);
    QCOMPARE(rows[0], QString("id,index,ok,request_hash,started_utc,finished_utc,wall_ms,pipeline_ms,write_ms,"
                              "shadow_fraction,fallback_fraction,shard,host,error"));
    QVERIFY(rows[1].startsWith("bad,4,0,")); // rows by id
    for (int i = 2; i <= 5; ++i) {
        const QStringList c = rows[i].split(',');
        QCOMPARE(c[0], QString("j%1").arg(i - 2, 3, 10, QChar('0')));
        QCOMPARE(c[2], QString("1"));
        QCOMPARE(c[3], QString::fromStdString(readDoneRecord((out + "/" + c[0] + "/done.json").toStdString())->requestHash));
        QVERIFY(c[6].toDouble() > 0 && c[7].toDouble() > 0);
        const double shadow = c[9].toDouble();
        QVERIFY(shadow >= 0 && shadow <= 1);
        QCOMPARE(c[10].toDouble(), 0.0); // the default scene's DEM covers every patch
        QCOMPARE(c[11], QString("0/1"));
    }
    QVERIFY(rows[6].startsWith("j999,,,") && rows[6].contains("no done-record"));
    // The shadow fraction is the layer's: count the written shadow mask's zeros through GDAL.
    const Run again = cli({"batch", jobs, "--out", dir + "/layers", "--layers"});
    QCOMPARE(again.code, 4);
    GDALAllRegister();
    GDALDatasetH ds = GDALOpen((dir + "/layers/j000/snapshot_shadow.tif").toUtf8().constData(), GA_ReadOnly);
    QVERIFY(ds);
    const int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
    std::vector<float> mask(std::size_t(w) * h);
    QCOMPARE(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, mask.data(), w, h, GDT_Float32, 0, 0), CE_None);
    GDALClose(ds);
    const double zeros = double(std::count(mask.begin(), mask.end(), 0.0f));
    const auto rec = readDoneRecord((dir + "/layers/j000/done.json").toStdString());
    QVERIFY(rec && rec->ok);
    QVERIFY(zeros > 0);
    QCOMPARE(rec->shadowFraction, zeros / double(mask.size()));
}

QTEST_GUILESS_MAIN(TestBatch)
#include "test_batch.moc"
