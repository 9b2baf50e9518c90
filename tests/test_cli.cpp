// sarsnap-cli as a user runs it: help, scene info on real and generated data, patch geometry,
// and clear errors with a non-zero exit for bad input.
#include "TestSupport.h"

#include <QFileInfo>
#include <QProcess>
#include <QTest>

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
} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void help();
    void sceneInfoDefault();
    void sceneInfoRealData();
    void patchGeometry();
    void errorsAreClear();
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
    for (const char* s : {"EPSG:4326", "2401 x 1681 posts", "3.000 x 3.000 arc-seconds", "building_concrete", "water",
                          "default patch"})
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
        r = cli({"scene", "info", dataDir_ + "/monaco/monaco.osm.gz"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("mapping 'osm'"));
        QVERIFY(r.out.contains("building_concrete"));
    }
    if (QFileInfo::exists(dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif")) {
        r = cli({"scene", "info", dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("UTM zone 10N"));
    }
}

void TestCli::patchGeometry()
{
    Run r = cli({"patch", "--scene", "default"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* s : {"radar in patch", "squint", "depression", "near edge", "corner far-left"}) QVERIFY2(r.out.contains(s), s);
    // Broadside by construction of the default scene.
    QVERIFY2(r.out.contains("squint           90.0"), qPrintable(r.out));
    r = cli({"patch", "--center", "10,10", "--range", "20", "--bearing", "45", "--alt", "15000", "--heading", "0",
             "--scale", "2.6", "--grid", "512"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains("37040.00 m (20.0000 nmi)"), qPrintable(r.out));
    QVERIFY(r.out.contains("squint           45.000"));
}

void TestCli::errorsAreClear()
{
    struct Case { QStringList args; const char* mustSay; };
    const QList<Case> cases = {
        {{"patch", "--scene", "default", "--range", "41", "--bearing", "60", "--alt", "5000"}, "40 nmi"},
        {{"patch", "--scene", "default", "--center", "47.2,-39.5", "--range", "5", "--bearing", "90", "--alt", "50"},
         "below the terrain"},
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

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
