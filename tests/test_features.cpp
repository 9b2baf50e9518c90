// Features: OSM (Monaco), Dutch BGT (Delft), land cover (Mt Hood) and a synthetic GeoJSON map
// to materials through the mapping tables; the building height rule.
#include "base/Error.h"
#include "scene/FeatureMapping.h"
#include "scene/FeatureSource.h"
#include "scene/LandCover.h"
#include "scene/MaterialTable.h"
#include "TestSupport.h"

#include <QFileInfo>
#include <QTest>

#include <fstream>
#include <map>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {
std::map<std::string, int> countByMaterial(const std::vector<Feature>& fs, const MaterialTable& m)
{
    std::map<std::string, int> out;
    for (const auto& f : fs) ++out[m.material(f.material).name];
    return out;
}
} // namespace

class TestFeatures : public QObject {
    Q_OBJECT
private slots:
    void tablesLoad();
    void heightRule();
    void matchPatterns();
    void monacoOsm();
    void delftBgt();
    void mtHoodLandCover();
    void badMappingNamesFileAndField();
};

void TestFeatures::tablesLoad()
{
    const MaterialTable t = MaterialTable::loadDefault();
    QVERIFY(t.find("water") >= 0);
    QVERIFY(t.material(t.find("water")).water);
    QVERIFY(!t.material(t.find("forest")).water);
    // The report's far-shore test treats intensities 0..3 as water: water materials map there.
    QVERIFY(t.reflectivity8(t.material(t.find("water")).reflectivityIndex) <= 3);
    QVERIFY(t.reflectivity8(t.material(t.find("asphalt")).reflectivityIndex) > 3);
    QCOMPARE(t.reflectivityTable().size(), std::size_t(32));
}

void TestFeatures::heightRule()
{
    const std::string dir = tempDir("features_height");
    std::ofstream(dir + "/b.geojson") << R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"building":"yes","height":"15 m"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},
 {"type":"Feature","properties":{"building":"yes","building:levels":"4"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},
 {"type":"Feature","properties":{"building":"house"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},
 {"type":"Feature","properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},
 {"type":"Feature","properties":{"building":"yes","height":"40 ft"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0],[0.001,0.001],[0,0]]]}},
 {"type":"Feature","properties":{"highway":"primary"},"geometry":{"type":"LineString","coordinates":[[0,0],[0.01,0.01]]}},
 {"type":"Feature","properties":{"amenity":"bench"},"geometry":{"type":"Point","coordinates":[0,0]}}
]})";
    const MaterialTable m = MaterialTable::loadDefault();
    const FeatureMapping osm = FeatureMapping::loadNamedOrFile("osm", m);
    FeatureLoadReport rep;
    const auto fs = loadFeatures(dir + "/b.geojson", osm, {}, false, &rep);
    QCOMPARE(rep.read, std::int64_t(7));
    QCOMPARE(rep.unmapped, std::int64_t(1)); // the bench
    QCOMPARE(fs.size(), std::size_t(6));
    QCOMPARE(fs[0].heightM, 15.0);                    // explicit height
    QCOMPARE(fs[1].heightM, 12.0);                    // 4 levels x 3 m
    QCOMPARE(fs[2].heightM, 6.0);                     // class default for a house
    QCOMPARE(fs[3].heightM, 8.0);                     // rule default
    QVERIFY(std::abs(fs[4].heightM - 12.192) < 1e-9); // 40 ft
    QCOMPARE(fs[5].kind, GeometryKind::Line);
    QCOMPARE(fs[5].widthM, 12.0);
    QCOMPARE(m.material(fs[5].material).name, std::string("asphalt"));
    QCOMPARE(fs[0].rings.front().size(), std::size_t(3)); // closing point dropped
}

void TestFeatures::matchPatterns()
{
    QVERIFY(FeatureMapping::matches("*", "x"));
    QVERIFY(!FeatureMapping::matches("*", ""));
    QVERIFY(FeatureMapping::matches("a|b|c", "b"));
    QVERIFY(!FeatureMapping::matches("a|b|c", "d"));
    QVERIFY(FeatureMapping::matches("300..399", "301"));
    QVERIFY(!FeatureMapping::matches("300..399", "400"));
    QVERIFY(!FeatureMapping::matches("300..399", "abc"));
    QCOMPARE(FeatureMapping::parseHeightM("12.5m").value(), 12.5);
    QVERIFY(!FeatureMapping::parseHeightM("tall").has_value());
}

void TestFeatures::monacoOsm()
{
    SARSNAP_REQUIRE_DATA("monaco/monaco.osm.gz");
    const std::string path = (dataDir_ + "/monaco/monaco.osm.gz").toStdString();
    QCOMPARE(guessMappingName(path), std::string("osm"));
    const MaterialTable m = MaterialTable::loadDefault();
    FeatureLoadReport rep;
    const auto fs = loadFeatures(path, FeatureMapping::loadNamedOrFile("osm", m), {}, false, &rep);
    int buildings = 0, coast = 0, defaulted = 0;
    for (const auto& f : fs) {
        if (f.code == "building") {
            // Footprints; a few buildings are mapped as OSM nodes and become point features.
            buildings += f.kind == GeometryKind::Polygon;
            QVERIFY(f.heightM > 0);
            QVERIFY(f.bbox[1] > 43.6 && f.bbox[3] < 43.8);
        }
        if (f.code == "coastline") {
            ++coast;
            QCOMPARE(f.kind, GeometryKind::Line);
        }
    }
    defaulted = static_cast<int>(rep.heightFromDefault);
    // The data README: about 970 building footprints, none with a height tag.
    QVERIFY2(buildings > 900 && buildings < 1100, qPrintable(QString::number(buildings)));
    QVERIFY(coast > 0);
    QVERIFY(defaulted > 800);
    const auto counts = countByMaterial(fs, m);
    QVERIFY(counts.count("building_concrete"));
    QVERIFY(counts.count("asphalt"));
}

void TestFeatures::delftBgt()
{
    SARSNAP_REQUIRE_DATA("delft/bgt_pand.sqlite");
    const MaterialTable m = MaterialTable::loadDefault();
    struct Case {
        const char* file;
        const char* material;
        int minCount;
    };
    for (const Case c : {Case{"bgt_pand.sqlite", "building_brick", 150}, Case{"bgt_waterdeel.sqlite", "water", 3},
                         Case{"bgt_wegdeel.sqlite", "concrete", 100}, Case{"bgt_begroeidterreindeel.sqlite", "grass", 90},
                         Case{"bgt_onbegroeidterreindeel.sqlite", "bare_soil", 40}}) {
        const std::string path = (dataDir_ + "/delft/" + c.file).toStdString();
        QCOMPARE(guessMappingName(path), std::string("bgt"));
        FeatureLoadReport rep;
        const auto fs = loadFeatures(path, FeatureMapping::loadNamedOrFile("bgt", m), {}, false, &rep);
        QCOMPARE(rep.unmapped, std::int64_t(0));
        const auto counts = countByMaterial(fs, m);
        QVERIFY2(counts.count(c.material) && counts.at(c.material) >= c.minCount, c.file);
        // EPSG:28992 reprojected to WGS84: Delft is at about 52.0 N, 4.36 E.
        QVERIFY(fs.front().bbox[1] > 51.9 && fs.front().bbox[3] < 52.1);
        QVERIFY(fs.front().bbox[0] > 4.2 && fs.front().bbox[2] < 4.5);
    }
}

void TestFeatures::mtHoodLandCover()
{
    SARSNAP_REQUIRE_DATA("mt_hood/lf_fbfm40_220_mt_hood_utm.tif");
    const MaterialTable m = MaterialTable::loadDefault();
    const auto lc = LandCover::open((dataDir_ + "/mt_hood/lf_fbfm40_220_mt_hood_utm.tif").toStdString(),
                                    LandCoverMapping::loadNamedOrFile("landfire_fbfm40", m));
    QCOMPARE(lc->width(), 1013);
    QCOMPARE(lc->height(), 799);
    QVERIFY(lc->codeCounts().count(92)); // snow and ice on the summit
    // The summit of Mt Hood (45.3736 N, 121.6959 W) is snow/ice or barren.
    const auto top = lc->at({45.3736, -121.6959});
    QVERIFY(top.material >= 0);
    const std::string name = m.material(top.material).name;
    QVERIFY2(name == "snow_ice" || name == "barren", name.c_str());
    // Every class present in the raster maps to a material.
    const auto mapping = LandCoverMapping::loadNamedOrFile("landfire_fbfm40", m);
    for (const auto& [code, n] : lc->codeCounts()) {
        if (code < 0) continue;
        QVERIFY2(mapping.find(code) != nullptr, qPrintable(QString("class %1 unmapped").arg(code)));
    }
}

void TestFeatures::badMappingNamesFileAndField()
{
    const std::string dir = tempDir("features_badmapping");
    std::ofstream(dir + "/bad.json") << R"({"rules":[{"match":{"building":"*"},"code":"b","material":"unobtainium"}]})";
    try {
        FeatureMapping::load(dir + "/bad.json", MaterialTable::loadDefault());
        QFAIL("unknown material must be refused");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("bad.json") && QString(e.what()).contains("rules[0].material") &&
                     QString(e.what()).contains("unobtainium"),
                 e.what());
    }
}

SARSNAP_TEST_MAIN(TestFeatures, QCoreApplication)
#include "test_features.moc"
