// sarsnap-cli as a user runs it: help, scene info on real and generated data, patch geometry,
// and clear errors with a non-zero exit for bad input.
#include "TestSupport.h"
#include "sar/RequestFields.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTest>

#include <nlohmann/json.hpp>

using namespace sarsnap::test;

namespace {
struct Run {
    int code = -1;
    QString out, err;
};

Run cli(const QStringList& args)
{
    QProcess p;
    p.start(qEnvironmentVariable("SARSNAP_CLI"), args);
    Run r;
    if (!p.waitForFinished(300000)) {
        p.kill();
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}
/// Writes `text` to `path` and returns the path.
QString writeFile(const QString& path, const char* text)
{
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) f.write(text);
    return path;
}
} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void help();
    void paramsListsEveryField();
    void sceneInfoDefault();
    void sceneInfoRealData();
    void patchGeometry();
    void errorsAreClear();
    void snapshotDefaultScene();
    void snapshotRealData();
    void snapshotParamsRoundTrip();
    void snapshotBadRequests();
    void outputsNeverOverwriteInputs();
    void aFullDiskLeavesNoHalfFiles();
};

void TestCli::help()
{
    for (const QStringList& a : {QStringList{"--help"}, QStringList{"scene", "--help"}, QStringList{"patch", "--help"}}) {
        const Run r = cli(a);
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("usage"), qPrintable(r.out));
    }
}

void TestCli::sceneInfoDefault()
{
    const Run r = cli({"scene", "info", "default"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* s : {"EPSG:4326", "2401 x 1681 posts", "3.000 x 3.000 arc-seconds", "building_concrete", "water", "default patch"})
        QVERIFY2(r.out.contains(s), s);
}

void TestCli::sceneInfoRealData()
{
    SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
    Run r = cli({"scene", "info", dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("DTED"));
    QVERIFY(r.out.contains("1201 x 1201 posts"));
    QVERIFY(r.out.contains("voids"));
    if (QFileInfo::exists(dataDir_ + "/monaco/N43E007.hgt.zip")) {
        r = cli({"scene", "info", "/vsizip/" + dataDir_ + "/monaco/N43E007.hgt.zip/N43E007.hgt"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("SRTMHGT"));
        r = cli({"scene", "info", dataDir_ + "/monaco/N43E007.hgt.zip"}); // the zip as a user names it
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("SRTMHGT"));
        r = cli({"scene", "info", dataDir_ + "/monaco/monaco.osm.gz"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("mapping 'osm'"));
        QVERIFY(r.out.contains("building_concrete"));
    } else {
        qInfo("%s: the Monaco part not run", qPrintable(noDataMessage("monaco/N43E007.hgt.zip")));
    }
    if (QFileInfo::exists(dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif")) {
        r = cli({"scene", "info", dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("UTM zone 10N"));
    } else {
        qInfo("%s: the Mt Hood part not run", qPrintable(noDataMessage("mt_hood/lf_elev_220_mt_hood_utm.tif")));
    }
}

void TestCli::patchGeometry()
{
    Run r = cli({"patch", "--scene", "default"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* s : {"radar in patch", "squint", "depression", "near edge", "corner far-left"}) QVERIFY2(r.out.contains(s), s);
    // Broadside by construction of the default scene.
    QVERIFY2(r.out.contains("squint           90.0"), qPrintable(r.out));
    r = cli({"patch", "--center", "10,10", "--range", "20", "--bearing", "45", "--alt", "15000", "--heading", "0", "--scale", "2.6",
             "--grid", "512"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("37040.00 m (20.0000 nmi)"), qPrintable(r.out));
    QVERIFY(r.out.contains("squint           45.000"));
}

void TestCli::errorsAreClear()
{
    struct Case {
        QStringList args;
        const char* mustSay;
    };
    const QList<Case> cases = {
        {{"patch", "--scene", "default", "--range", "41", "--bearing", "60", "--alt", "5000"}, "40 nmi"},
        {{"patch", "--scene", "default", "--center", "47.2,-39.5", "--range", "5", "--bearing", "90", "--alt", "50"}, "below the terrain"},
        {{"patch", "--scene", "default", "--grid", "12"}, "grid"},
        {{"patch", "--scene", "default", "--frobnicate", "1"}, "unknown option --frobnicate"},
        {{"patch", "--center", "abc,1", "--ownship", "1,1,1000"}, "--center"},
        {{"scene", "info", "/nonexistent/dem.tif"}, "/nonexistent/dem.tif"},
        {{"scene", "info", "/nonexistent/scene.json"}, "/nonexistent/scene.json"},
        {{"warp"}, "unknown command"},
    };
    for (const Case& c : cases) {
        const Run r = cli(c.args);
        QVERIFY2(r.code > 0 && r.code < 3, qPrintable(c.args.join(' ') + " -> exit " + QString::number(r.code)));
        QVERIFY2(r.err.contains(c.mustSay), qPrintable(c.args.join(' ') + ": " + r.err));
    }
}

void TestCli::snapshotDefaultScene()
{
    const QString out = QString::fromStdString(tempDir("cli_snapshot_default"));
    const Run r = cli({"snapshot", "--scene", "default", "--out", out + "/snap", "--layers", "--gain", "1.5,10"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* f :
         {".png", ".tif", ".json", "_elevation.tif", "_height.tif", "_reflectivity.tif", "_shadow.tif", "_incidence.tif", "_prenoise.tif"})
        QVERIFY2(QFileInfo(out + "/snap" + f).size() > 0, f);
    QFile json(out + "/snap.json");
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QByteArray j = json.readAll();
    for (const char* k :
         {"\"squintDeg\"", "\"depressionDeg\"", "\"fallbackFraction\"", "\"timingsMs\"", "\"skippedStages\"", "\"radar\"", "\"request\""})
        QVERIFY2(j.contains(k), k);
    QVERIFY(r.out.contains("planView"));
}

void TestCli::snapshotRealData()
{
    SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
    const QString out = QString::fromStdString(tempDir("cli_snapshot_real"));
    // São Tomé from the north at 20 nmi: DTED alone, the island in the sea.
    Run r = cli({"snapshot", "--dem", dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1", "--center", "0.25,6.6", "--scale", "2.6", "--range",
                 "20", "--bearing", "180", "--alt", "15000", "--heading", "90", "--out", out + "/saotome"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(QFileInfo(out + "/saotome.png").size() > 0);
    if (QFileInfo::exists(dataDir_ + "/monaco/monaco.osm.gz")) {
        // Monaco: SRTM through /vsizip/ with the OSM buildings, from the sea to the south.
        r = cli({"snapshot",
                 "--dem",
                 "/vsizip/" + dataDir_ + "/monaco/N43E007.hgt.zip/N43E007.hgt",
                 "--features",
                 dataDir_ + "/monaco/monaco.osm.gz",
                 "--center",
                 "43.737,7.423",
                 "--scale",
                 "0.65",
                 "--range",
                 "12",
                 "--bearing",
                 "0",
                 "--alt",
                 "8000",
                 "--heading",
                 "60",
                 "--out",
                 out + "/monaco",
                 "--layers"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("features drawn"), qPrintable(r.out));
        QVERIFY(!r.out.contains(" 0 features drawn"));
    } else {
        qInfo("%s: the Monaco part not run", qPrintable(noDataMessage("monaco/monaco.osm.gz")));
    }
}

void TestCli::snapshotParamsRoundTrip()
{
    const QString out = QString::fromStdString(tempDir("cli_snapshot_params"));
    Run r = cli({"snapshot", "--scene", "default", "--grid", "128", "--seed", "9", "--mode", "search", "--fidelity", "fast", "--out",
                 out + "/a", "--save-request", out + "/request.json"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = cli({"snapshot", "--params", out + "/request.json", "--out", out + "/b"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile a(out + "/a.tif"), b(out + "/b.tif");
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QVERIFY2(a.readAll() == b.readAll(), "the saved request reproduces the snapshot byte for byte");
    // So does the snapshot's own summary JSON (its request is nested under "request").
    r = cli({"snapshot", "--params", out + "/a.json", "--out", out + "/d"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile d(out + "/d.tif");
    QVERIFY(d.open(QIODevice::ReadOnly));
    a.seek(0);
    QVERIFY2(a.readAll() == d.readAll(), "the summary JSON reproduces the snapshot byte for byte");
    // Options override the file.
    r = cli({"snapshot", "--params", out + "/request.json", "--seed", "10", "--out", out + "/c"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile c2(out + "/c.tif");
    QVERIFY(c2.open(QIODevice::ReadOnly));
    a.seek(0);
    QVERIFY(a.readAll() != c2.readAll());
}

void TestCli::snapshotBadRequests()
{
    const QString out = QString::fromStdString(tempDir("cli_snapshot_bad"));
    struct Case {
        QStringList args;
        const char* mustSay;
    };
    QList<Case> cases = {
        {{"snapshot", "--scene", "default", "--range", "41", "--bearing", "60", "--alt", "5000", "--out", out + "/x"}, "40 nmi"},
        {{"snapshot", "--scene", "default", "--center", "47.2,-39.5", "--range", "5", "--bearing", "90", "--alt", "50", "--out",
          out + "/x"},
         "below the terrain"},
        {{"snapshot", "--scene", "default", "--mode", "warp", "--out", out + "/x"}, "unknown radar mode 'warp'"},
        {{"snapshot", "--scene", "default", "--center", "10,10", "--range", "10", "--bearing", "0", "--alt", "9000", "--out", out + "/x"},
         "entirely off the DEM"},
        {{"snapshot", "--scene", "default", "--fidelity", "perfect", "--out", out + "/x"}, "perfect"},
        {{"snapshot", "--scene", "default"}, "--out"},
        {{"snapshot", "--scene", "default", "--out", "/nonexistent/dir/x"}, "/nonexistent/dir"},
        {{"snapshot", "--params", "/nonexistent/request.json", "--out", out + "/x"}, "/nonexistent/request.json: file not found"},
        {{"snapshot", "--scene", "default", "--params", writeFile(out + "/overflow.json", R"({"params":{"noise":{"sigma":1e309}}})"),
          "--out", out + "/x"},
         "overflow.json: not valid JSON: number overflow parsing '1e309'"},
        {{"snapshot", "--scene", "default", "--params", writeFile(out + "/typo.json", R"({"params":{"nosie":{"sigma":3}}})"), "--out",
          out + "/x"},
         "typo.json: params.nosie: unknown field (did you mean 'noise'?)"},
        {{"snapshot", "--dem", "/nonexistent/terrain.dt1", "--out", out + "/x"}, "/nonexistent/terrain.dt1: file not found"},
        {{"snapshot", "--scene", "default", "--params", writeFile(out + "/sigma.json", R"({"params":{"noise":{"sigma":1e308}}})"), "--out",
          out + "/x"},
         "params.noise.sigma: 1e+308 is not allowed: must be 0..255"},
        {{"snapshot", "--scene", "default", "--params",
          writeFile(out + "/kernel.json", R"({"params":{"blur":{"largeRows":1000000,"largeCols":1000000}}})"), "--out", out + "/x"},
         "params.blur.largeRows: 1000000 is not allowed"},
        {{"snapshot", "--scene", "default", "--params", writeFile(out + "/rays.json", R"({"params":{"shadow":{"raySamplesPerPost":1e6}}})"),
          "--out", out + "/x"},
         "params.shadow.raySamplesPerPost"},
    };
    for (const Case& c : cases) {
        const Run r = cli(c.args);
        QVERIFY2(r.code > 0 && r.code < 3, qPrintable(c.args.join(' ') + " -> exit " + QString::number(r.code) + " " + r.err));
        QVERIFY2(r.err.contains(c.mustSay), qPrintable(c.args.join(' ') + ": " + r.err));
    }
}

void TestCli::outputsNeverOverwriteInputs()
{
    // `--params q1.json --out q1` must not replace the request file with the snapshot's summary.
    const QString dir = QString::fromStdString(tempDir("cli_no_overwrite"));
    Run r = cli({"snapshot", "--scene", "default", "--grid", "64", "--save-request", dir + "/q1.json", "--out", dir + "/first"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QFile q(dir + "/q1.json");
    QVERIFY(q.open(QIODevice::ReadOnly));
    const QByteArray before = q.readAll();
    q.close();
    r = cli({"snapshot", "--params", dir + "/q1.json", "--out", dir + "/q1"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("q1.json") && r.err.contains("is an input of this run"), qPrintable(r.err));
    QVERIFY(q.open(QIODevice::ReadOnly));
    QCOMPARE(q.readAll(), before);
    QVERIFY(!QFileInfo::exists(dir + "/q1.png")); // refused before any work
    // The DEM named as an output layer's name: refused too.
    r = cli({"snapshot", "--dem", dir + "/first.tif", "--out", dir + "/first", "--grid", "64"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("first.tif") && r.err.contains("is an input of this run"), qPrintable(r.err));
}

void TestCli::aFullDiskLeavesNoHalfFiles()
{
    // A file-size limit of 20 kB (prlimit, as a full disk would stop a write): the export fails
    // naming a file, exits non-zero, and leaves none of its files, temporary or final; an earlier
    // export under the same name stays whole.
    if (QProcess::execute("prlimit", {"--version"}) != 0) QSKIP("prlimit (util-linux) is not available");
    const QString dir = QString::fromStdString(tempDir("cli_full_disk"));
    Run r = cli({"snapshot", "--scene", "default", "--grid", "64", "--out", dir + "/s"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    auto listing = [&] { return QDir(dir).entryList(QDir::Files | QDir::Hidden, QDir::Name); };
    const QStringList earlier = listing();
    QCOMPARE(earlier, QStringList({"s.json", "s.png", "s.tif"}));
    QFile png(dir + "/s.png");
    QVERIFY(png.open(QIODevice::ReadOnly));
    const QByteArray oldPng = png.readAll();
    png.close();
    QProcess p;
    p.start("prlimit", {"--fsize=20000", qEnvironmentVariable("SARSNAP_CLI"), "snapshot", "--scene", "default", "--grid", "1024", "--seed",
                        "7", "--layers", "--out", dir + "/s"});
    QVERIFY(p.waitForFinished(300000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 1, qPrintable(QString::number(p.exitCode()) + " " + err));
    QVERIFY2(err.contains(dir + "/s") && err.contains("cannot"), qPrintable(err));
    QCOMPARE(listing(), earlier); // no temporaries, no new layers
    QVERIFY(png.open(QIODevice::ReadOnly));
    QCOMPARE(png.readAll(), oldPng);
}

void TestCli::paramsListsEveryField()
{
    // The listing is the table itself: every field once, in order, with its default (a default
    // request's value), its allowed values and the stage it re-runs; the text form names each.
    const Run j = cli({"params", "--json"});
    QCOMPARE(j.code, 0);
    const nlohmann::json listed = nlohmann::json::parse(j.out.toStdString());
    const auto& fields = sarsnap::core::requestFields();
    QCOMPARE(listed.size(), fields.size());
    const sarsnap::core::SnapshotRequest defaults;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const auto& f = fields[i];
        QCOMPARE(listed[i]["path"].get<std::string>(), f.path);
        QVERIFY2(listed[i]["default"] == f.toJson(defaults), f.path.c_str());
        QCOMPARE(listed[i]["allowed"].get<std::string>(), sarsnap::core::describeRange(f));
        QCOMPARE(listed[i]["stage"].get<std::string>(), std::string(sarsnap::core::stageName(f.stage)));
        QVERIFY2(!listed[i]["description"].get<std::string>().empty(), f.path.c_str());
        if (f.isNumeric()) QVERIFY2(listed[i]["min"] == f.min && listed[i]["max"] == f.max, f.path.c_str());
    }
    const Run t = cli({"params"});
    QCOMPARE(t.code, 0);
    for (const auto& f : fields) QVERIFY2(t.out.contains(QString::fromStdString(f.path + " ")), f.path.c_str());
    const Run bad = cli({"params", "--bogus"});
    QCOMPARE(bad.code, 1);
    QVERIFY2(bad.err.contains("--bogus"), qPrintable(bad.err));
}

SARSNAP_TEST_MAIN(TestCli, QCoreApplication)
#include "test_cli.moc"
