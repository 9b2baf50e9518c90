// Scenes: the embedded default scene (deterministic bytes, what it contains),
// manifests and their errors.
#include "scene/DefaultScene.h"
#include "base/Error.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"
#include "TestSupport.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTest>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {
std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void expectError(const std::string& manifest, const QStringList& mustContain)
{
    try {
        Scene::loadManifest(manifest);
        QFAIL(qPrintable("no error for " + QString::fromStdString(manifest)));
    } catch (const InputError& e) {
        for (const QString& s : mustContain) QVERIFY2(QString(e.what()).contains(s), e.what());
    }
}
} // namespace

class TestScene : public QObject {
    Q_OBJECT
private slots:
    void defaultSceneIsDeterministic();
    void defaultSceneContents();
    void defaultSceneIsReusedFromCache();
    void manifestErrorsNameFileAndField();
    void patchDefaultsWithoutOwnship();
    void bareDemWithFeaturesCentresOnThem();
    void bareDemScene();
    void landCoverManifestDrivesMaterials();
};

void TestScene::defaultSceneIsDeterministic()
{
    const std::string a = tempDir("scene_a"), b = tempDir("scene_b");
    QElapsedTimer t;
    t.start();
    writeDefaultScene(a);
    const qint64 ms = t.elapsed();
    // Printed, not asserted: a timing under a loaded CI machine is not a test (the bench reports it).
    qInfo("default scene generated in %lld ms", ms);
    writeDefaultScene(b);
    for (const char* f : {"terrain.tif", "features.gpkg", "scene.json"}) {
        const std::string x = readAll(a + "/" + f), y = readAll(b + "/" + f);
        QVERIFY2(!x.empty(), f);
        QVERIFY2(x == y, qPrintable(QString("%1 differs between two builds").arg(f)));
    }
}

void TestScene::defaultSceneContents()
{
    const auto s = Scene::loadManifest(defaultSceneManifest());
    const MaterialTable& m = s->materials();
    std::set<std::string> codes;
    std::set<double> buildingHeights;
    for (const auto& f : s->features()) {
        codes.insert(f.code);
        if (f.code == "building") buildingHeights.insert(f.heightM);
    }
    for (const char* c : {"building", "lake", "river", "road", "main_road", "forest", "field"}) QVERIFY2(codes.count(c), c);
    QVERIFY2(buildingHeights.size() >= 10, "buildings of several heights");
    QVERIFY(*buildingHeights.rbegin() >= 40);
    // Coast: the west is sea by the sea rule, the town is land, the lake is water but not sea.
    QVERIFY(s->isSea({47.3, -40.5}));
    const LatLon town = s->defaults().patchCenter;
    QVERIFY(!s->isSea(town));
    QVERIFY(s->elevation(town).elevationM > 0);
    // Ridges steep enough for long shadows: more than 1000 m of relief inland.
    QVERIFY(s->dems().front()->overviewMaxM() > 1500);
    // The default request is valid: within 40 nmi, the ownship above the terrain and the sea.
    const auto& own = s->defaults().ownship;
    QVERIFY(s->isSea(own.position));
    QVERIFY(geodesicInverse(own.position, town).distanceM < 40 * 1852);
    QVERIFY(m.find("building_concrete") >= 0);
}

void TestScene::defaultSceneIsReusedFromCache()
{
    const std::string m1 = defaultSceneManifest();
    const auto t1 = std::filesystem::last_write_time(m1);
    const std::string m2 = defaultSceneManifest();
    QCOMPARE(m1, m2);
    QCOMPARE(std::filesystem::last_write_time(m2), t1);
}

void TestScene::manifestErrorsNameFileAndField()
{
    const std::string dir = tempDir("scene_errors");
    const std::string good = defaultSceneManifest();
    const std::string demPath = (std::filesystem::path(good).parent_path() / "terrain.tif").string();
    std::ofstream(dir + "/noname.json") << R"({"dems":[{"path":")" << demPath << R"("}]})";
    expectError(dir + "/noname.json", {"noname.json", "name", "missing"});
    std::ofstream(dir + "/nodempath.json") << R"({"name":"x","dems":[{"file":"a.tif"}]})";
    expectError(dir + "/nodempath.json", {"nodempath.json", "dems[0].path", "missing"});
    std::ofstream(dir + "/baddem.json") << R"({"name":"x","dems":[{"path":"nowhere.dt1"}]})";
    expectError(dir + "/baddem.json", {"baddem.json", "dems[0].path", "nowhere.dt1", "file not found"});
    std::ofstream(dir + "/junk.dt1") << "not a raster";
    std::ofstream(dir + "/junkdem.json") << R"({"name":"x","dems":[{"path":"junk.dt1"}]})";
    expectError(dir + "/junkdem.json", {"junkdem.json", "junk.dt1", "cannot open as a raster DEM"});
    std::ofstream(dir + "/badjson.json") << R"({"name": "x", )";
    expectError(dir + "/badjson.json", {"badjson.json", "JSON"});
    std::ofstream(dir + "/badtype.json") << R"({"name":"x","dems":[{"path":")" << demPath
                                         << R"("}],"defaults":{"patch":{"lat":"north","lon":1},"ownship":{}}})";
    expectError(dir + "/badtype.json", {"badtype.json", "defaults.patch.lat", "number"});
    std::ofstream(dir + "/badfeatures.json") << R"({"name":"x","dems":[{"path":")" << demPath
                                             << R"("}],"features":[{"path":"none.gpkg","mapping":"osm"}]})";
    expectError(dir + "/badfeatures.json", {"badfeatures.json", "features[0]", "none.gpkg", "file not found"});
    expectError(dir + "/absent.json", {"absent.json", "file not found"});
}

void TestScene::patchDefaultsWithoutOwnship()
{
    // defaults.patch but no defaults.ownship: the ownship as for a bare DEM, and a note says so.
    const std::string dir = tempDir("scene_noownship");
    const std::string demPath = (std::filesystem::path(defaultSceneManifest()).parent_path() / "terrain.tif").string();
    std::ofstream(dir + "/m.json") << R"({"name":"x","dems":[{"path":")" << demPath
                                   << R"("}],"defaults":{"patch":{"lat":47.3,"lon":-40.0,"scaleNmi":2.6}}})";
    const auto s = Scene::loadManifest(dir + "/m.json");
    const auto& d = s->defaults();
    QCOMPARE(d.scaleNmi, 2.6);
    const GeodesicInverse g = geodesicInverse(d.ownship.position, d.patchCenter);
    QVERIFY2(std::abs(g.distanceM - 18520.0) < 0.01, qPrintable(QString::number(g.distanceM))); // 10 nmi
    QVERIFY(std::abs(g.azimuth1Deg) < 1e-6);                                                    // patch due north
    QVERIFY(d.ownship.altFt * 0.3048 > s->dems().front()->overviewMaxM());                      // above every ridge
    QCOMPARE(s->notes().size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(s->notes().front()).contains("defaults.ownship"), s->notes().front().c_str());
}

void TestScene::bareDemWithFeaturesCentresOnThem()
{
    // Monaco's SRTM tile is 73 % sea; its centre (43.5 N, 7.5 E) is open water. With the OSM
    // features the default patch goes where they are: Monaco, 43.73 N 7.42 E.
    SARSNAP_REQUIRE_DATA("monaco/monaco.osm.gz");
    const auto s =
        Scene::fromFiles((dataDir_ + "/monaco/N43E007.hgt.zip").toStdString(), {(dataDir_ + "/monaco/monaco.osm.gz").toStdString()});
    const auto& d = s->defaults();
    QVERIFY2(std::abs(d.patchCenter.latDeg - 43.735) < 0.03 && std::abs(d.patchCenter.lonDeg - 7.42) < 0.03,
             qPrintable(QString("%1, %2").arg(d.patchCenter.latDeg).arg(d.patchCenter.lonDeg)));
    QVERIFY(!s->isSea(d.patchCenter));
}

void TestScene::bareDemScene()
{
    SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
    const auto s = Scene::fromFiles((dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1").toStdString(), {});
    QVERIFY(s->features().empty());
    // Defaults derived from the data: patch at the DEM centre, ownship 10 nmi south, above it.
    const auto& d = s->defaults();
    QVERIFY(std::abs(d.patchCenter.latDeg - 0.5) < 0.01);
    QVERIFY(d.ownship.altFt * 0.3048 > s->dems().front()->overviewMaxM());
}

void TestScene::landCoverManifestDrivesMaterials()
{
    SARSNAP_REQUIRE_DATA("mt_hood/lf_fbfm40_220_mt_hood_utm.tif");
    const std::string dir = tempDir("scene_landcover");
    std::ofstream(dir + "/hood.json") << R"({"name": "Mt Hood", "dems": [{"path": ")" << dataDir_.toStdString()
                                      << R"(/mt_hood/lf_elev_220_mt_hood_utm.tif"}], "landCover": [{"path": ")" << dataDir_.toStdString()
                                      << R"(/mt_hood/lf_fbfm40_220_mt_hood_utm.tif", "mapping": "landfire_fbfm40"}],
        "terrain": {"seaRule": false},
        "defaults": {"patch": {"lat": 45.3736, "lon": -121.6959, "scaleNmi": 2.6, "grid": 128},
                     "ownship": {"lat": 45.45, "lon": -121.6959, "altFt": 20000, "headingDeg": 90}}})";
    const auto s = Scene::loadManifest(dir + "/hood.json");
    QCOMPARE(s->landCovers().size(), std::size_t(1));
    SnapshotRequest r;
    r.patch.center = s->defaults().patchCenter;
    r.patch.scaleNmi = s->defaults().scaleNmi;
    r.patch.grid = s->defaults().grid;
    r.patch.ownship = s->defaults().ownship;
    SnapshotPipeline pipe(s);
    const Snapshot snap = pipe.run(r);
    // The summit is snow, ice or barren; the flanks carry timber with a SAR height.
    const std::string summit = s->materials().material(snap.planView->material.at<std::uint16_t>(64, 64)).name;
    QVERIFY2(summit == "snow_ice" || summit == "barren", summit.c_str());
    std::set<std::string> seen;
    for (int row = 0; row < 128; row += 4)
        for (int col = 0; col < 128; col += 4)
            seen.insert(s->materials().material(snap.planView->material.at<std::uint16_t>(row, col)).name);
    QVERIFY2(seen.size() >= 3, qPrintable(QString::number(seen.size())));
    double hmax = 0;
    cv::minMaxLoc(snap.planView->height, nullptr, &hmax);
    QVERIFY(hmax >= 20.0); // timber classes: 20 m canopy
}

SARSNAP_TEST_MAIN(TestScene, QCoreApplication)
#include "test_scene.moc"
