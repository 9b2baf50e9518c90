// Area-true feature footprints: the plan view's feature layer against gdal_rasterize
// (pixel centre inside, no ALL_TOUCHED) on Monaco's OSM buildings, and analytic footprints of
// polygons, lines and points of stated sizes.
#include "patch/FeatureRaster.h"
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "PipelineFixtures.h"
#include "TestSupport.h"

#include <gdal_priv.h>
#include <opencv2/imgproc.hpp>

#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <numeric>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

/// The plan view's features in its drawing order (priority, then file order), as the plan view
/// sorts them; only those whose bounding box can touch the patch matter, and the others fall
/// outside the raster anyway.
std::vector<int> drawingOrder(const Scene& scene)
{
    std::vector<int> order(scene.features().size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scene.features()[a].priority < scene.features()[b].priority; });
    return order;
}

/// gdal_rasterize of every polygon feature in drawing order, burning 1 + its index, on the
/// patch's own pixel grid: vertices go through the same PatchGeometry::latLonToPixel as the plan
/// view's, written as (column, -row) so that a north-up raster of unit pixels is the pixel grid.
cv::Mat gdalFeatureIds(const Scene& scene, const PatchGeometry& g, const std::string& dir)
{
    const std::string json = dir + "/footprints.geojson", tif = dir + "/footprints.tif";
    {
        std::ofstream out(json);
        out << std::setprecision(12) << R"({"type":"FeatureCollection","features":[)";
        bool first = true;
        for (int idx : drawingOrder(scene)) {
            const Feature& f = scene.features()[idx];
            if (f.kind != GeometryKind::Polygon) continue;
            out << (first ? "" : ",") << R"({"type":"Feature","properties":{"id":)" << idx + 1
                << R"(},"geometry":{"type":"Polygon","coordinates":[)";
            first = false;
            for (std::size_t r = 0; r < f.rings.size(); ++r) {
                out << (r ? "," : "") << "[";
                for (std::size_t i = 0; i <= f.rings[r].size(); ++i) {
                    double row = 0, col = 0;
                    g.latLonToPixel(f.rings[r][i % f.rings[r].size()], row, col);
                    out << (i ? "," : "") << "[" << col << "," << -row << "]";
                }
                out << "]";
            }
            out << "]}}";
        }
        out << "]}";
    }
    const QString n = QString::number(g.grid());
    QString log;
    const int rc = runProcess("gdal_rasterize",
                              {"-q", "-a", "id", "-ot", "Int32", "-init", "0", "-te", "0", "-" + n, n, "0", "-ts", n, n,
                               QString::fromStdString(json), QString::fromStdString(tif)},
                              &log);
    if (rc != 0) qFatal("gdal_rasterize failed (%d): %s", rc, qPrintable(log));
    GDALDatasetUniquePtr ds(GDALDataset::Open(tif.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    cv::Mat ids(g.grid(), g.grid(), CV_32S);
    if (!ds || ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, g.grid(), g.grid(), ids.data, g.grid(), g.grid(), GDT_Int32, 0, 0) != CE_None)
        qFatal("cannot read %s", tif.c_str());
    return ids;
}

/// OpenCV's fillPoly (the touched-pixel rule: every pixel the outline touches) of the polygon
/// features, for the printed comparison.
cv::Mat touchedFeatureIds(const Scene& scene, const PatchGeometry& g)
{
    cv::Mat ids(g.grid(), g.grid(), CV_32S, cv::Scalar(0));
    for (int idx : drawingOrder(scene)) {
        const Feature& f = scene.features()[idx];
        if (f.kind != GeometryKind::Polygon) continue;
        std::vector<std::vector<cv::Point>> rings;
        for (const auto& ring : f.rings) {
            rings.emplace_back();
            for (const LatLon& p : ring) {
                double row = 0, col = 0;
                g.latLonToPixel(p, row, col);
                rings.back().emplace_back(static_cast<int>(std::lround((col - 0.5) * 256)),
                                          static_cast<int>(std::lround((row - 0.5) * 256)));
            }
        }
        cv::fillPoly(ids, rings, cv::Scalar(idx + 1), cv::LINE_8, 8);
    }
    return ids;
}

} // namespace

class TestFootprints : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { GDALAllRegister(); }

    void monacoBuildingsAgainstGdalRasterize_data()
    {
        QTest::addColumn<double>("scaleNmi");
        QTest::addColumn<int>("grid");
        QTest::newRow("0.65 nmi, 512 (2.4 m pixels)") << 0.65 << 512;
        QTest::newRow("1.3 nmi, 1024 (2.4 m pixels)") << 1.3 << 1024;
        QTest::newRow("2.6 nmi, 512 (9.4 m pixels)") << 2.6 << 512;
    }
    void monacoBuildingsAgainstGdalRasterize()
    {
        SARSNAP_REQUIRE_DATA("monaco/monaco.osm.gz");
        QFETCH(double, scaleNmi);
        QFETCH(int, grid);
        const auto scene = Scene::fromFiles("/vsizip/" + (dataDir_ + "/monaco/N43E007.hgt.zip").toStdString() + "/N43E007.hgt",
                                            {(dataDir_ + "/monaco/monaco.osm.gz").toStdString()});
        // From the sea, squinted, so the patch is turned against north (the test_cli case).
        const PatchGeometry g(patchAtRangeBearing({43.737, 7.423}, scaleNmi, grid, 12, 0, 8000, 60));
        PlanViewParams p;
        p.texture = false;
        const PlanView pv = buildPlanView(*scene, g, p);
        const cv::Mat theirs = gdalFeatureIds(*scene, g, tempDir("footprints_" + std::to_string(grid) + "_" + std::to_string(scaleNmi)));
        const cv::Mat touched = touchedFeatureIds(*scene, g);

        // Compared where neither side shows a line or point feature on top (gdal_rasterize is given
        // the polygons only).
        auto isBuilding = [&](int id) { return id > 0 && scene->features()[id - 1].code == "building"; };
        auto isPolygonOrNone = [&](int id) { return id == 0 || scene->features()[id - 1].kind == GeometryKind::Polygon; };
        long ours = 0, gdal = 0, old = 0, differ = 0, judged = 0;
        for (int r = 0; r < grid; ++r)
            for (int c = 0; c < grid; ++c) {
                const int a = pv.featureId.at<int>(r, c);
                if (!isPolygonOrNone(a)) continue;
                const int b = theirs.at<int>(r, c);
                ++judged;
                ours += isBuilding(a);
                gdal += isBuilding(b);
                old += isBuilding(touched.at<int>(r, c));
                differ += a != b;
            }
        const double countDiff = gdal ? std::abs(ours - gdal) / static_cast<double>(gdal) : 0;
        qInfo("building pixels: ours %ld, gdal_rasterize %ld (%.3f %% apart), outline-touched rule %ld (%+.1f %%); "
              "feature ids differ on %ld of %ld pixels",
              ours, gdal, 100 * countDiff, old, gdal ? 100.0 * (old - gdal) / gdal : 0.0, differ, judged);
        QVERIFY2(gdal > 1000, "the patch must hold Monaco's buildings");
        // Same vertices, same rule: only centres exactly on an edge may differ (0.1 %).
        QVERIFY2(countDiff < 1e-3, qPrintable(QString("building pixel counts %1 vs %2").arg(ours).arg(gdal)));
        QVERIFY2(differ < 1e-3 * judged, qPrintable(QString("%1 pixels differ").arg(differ)));
    }

    void analyticFootprints()
    {
        // Area-true: a 10.2 x 5.9 pixel rectangle at an offset holds 10 x 6 centres; a 45-degree
        // square of side 20 pixels holds about its area (400) of them; a line 4 pixels wide and
        // 50 long about 4 x 50 + the round caps (pi 2^2); a point of diameter 6 about 28.
        cv::Mat ids(128, 128, CV_32S, cv::Scalar(0));
        fillPolygonCentres(ids, {{{10.2, 20.4}, {20.4, 20.4}, {20.4, 26.3}, {10.2, 26.3}}}, 1);
        QCOMPARE(cv::countNonZero(ids == 1), 10 * 6);
        const double h = 10 * std::sqrt(2.0);
        fillPolygonCentres(ids, {{{70.23, 40.37 - h}, {70.23 + h, 40.37}, {70.23, 40.37 + h}, {70.23 - h, 40.37}}}, 2);
        QVERIFY2(std::abs(cv::countNonZero(ids == 2) - 400) <= 12, qPrintable(QString::number(cv::countNonZero(ids == 2))));
        // A hole: a square of 40 x 40 with a 20 x 20 hole holds 1200.
        fillPolygonCentres(ids, {{{10, 70}, {50, 70}, {50, 110}, {10, 110}}, {{20, 80}, {40, 80}, {40, 100}, {20, 100}}}, 3);
        QCOMPARE(cv::countNonZero(ids == 3), 1200);
        cv::Mat lines(128, 128, CV_32S, cv::Scalar(0));
        drawLineCentres(lines, {{60.3, 70.1}, {110.3, 70.1}}, 4.0, 1);
        QVERIFY(std::abs(cv::countNonZero(lines == 1) - (200 + M_PI * 4)) <= 6);
        drawLineCentres(lines, {{60.0, 100.0}, {100.0, 120.0}}, 0.5, 2); // narrower than a pixel: one connected pixel line
        QVERIFY(cv::countNonZero(lines == 2) >= 40);
        drawPointCentres(lines, {30.2, 30.7}, 6.0, 3);
        QVERIFY(std::abs(cv::countNonZero(lines == 3) - M_PI * 9) <= 4);
        drawPointCentres(lines, {10.2, 10.7}, 0.3, 4); // a footprint smaller than a pixel: one pixel
        QCOMPARE(cv::countNonZero(lines == 4), 1);
        QCOMPARE(lines.at<int>(10, 10), 4);
    }
};

SARSNAP_TEST_MAIN(TestFootprints, QCoreApplication)
#include "test_footprints.moc"
