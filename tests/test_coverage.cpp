// Radar coverage (patch/Coverage, output/CoverageWriter, sarsnap-cli coverage): the flat-sea
// radio horizon against sqrt(2 k R H) with R the Gaussian radius from WGS84's closed form, and
// real terrain against GDAL's own gdal_viewshed run on the same ground (the DEM warped by
// gdalwarp onto the coverage's CRS and cells, -cc 0.75 for 4/3 earth).
#include "TestSupport.h"

#include "base/Error.h"
#include "output/CoverageWriter.h"
#include "patch/Coverage.h"
#include "scene/Scene.h"

#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QtTest>

#include <gdal_priv.h>

#include <cmath>
#include <fstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

struct Raster {
    int w = 0, h = 0;
    double gt[6] = {};
    std::string wkt;
    std::vector<float> v;
    bool hasNoData = false;
    double noData = 0;
};

Raster readRaster(const std::string& path)
{
    Raster r;
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
    if (!ds) return r;
    r.w = ds->GetRasterXSize();
    r.h = ds->GetRasterYSize();
    ds->GetGeoTransform(r.gt);
    if (const OGRSpatialReference* s = ds->GetSpatialRef()) {
        char* w = nullptr;
        s->exportToWkt(&w);
        r.wkt = w;
        CPLFree(w);
    }
    int has = 0;
    r.noData = ds->GetRasterBand(1)->GetNoDataValue(&has);
    r.hasNoData = has != 0;
    r.v.resize(static_cast<std::size_t>(r.w) * r.h);
    if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, r.w, r.h, r.v.data(), r.w, r.h, GDT_Float32, 0, 0) != CE_None) r.v.clear();
    return r;
}

/// Runs a program; returns its exit code (stdout+stderr into `log`).
/// Gaussian radius sqrt(M N) of WGS84 at latitude lat (degrees), metres.
double wgs84GaussianRadiusM(double latDeg)
{
    const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
    const double s = std::sin(latDeg * M_PI / 180), w = 1 - e2 * s * s;
    return a * std::sqrt(1 - e2) / w;
}

} // namespace

class TestCoverage : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        installGdalErrorHandler();
        GDALAllRegister();
    }
    void flatSeaRadioHorizon_data();
    void flatSeaRadioHorizon();
    void flatEarthSeesEverything();
    void refusesBadFields();
    void againstGdalViewshed_data();
    void againstGdalViewshed();
    void cliWritesAtomicallyAndRefusesInputs();
};

namespace {
/// A flat sea of 0 m, 3 x 3 degrees of 30" posts around (lat, lon).
std::string flatSea(const std::string& dir, double lat, double lon)
{
    const int n = 360;
    const double gt[6] = {lon - 1.5, 3.0 / n, 0, lat + 1.5, 0, -3.0 / n};
    const std::string path = dir + "/sea.tif";
    writeRaster(path, n, n, gt, 4326, std::vector<float>(static_cast<std::size_t>(n) * n, 0.0f));
    return path;
}
} // namespace

void TestCoverage::flatSeaRadioHorizon_data()
{
    QTest::addColumn<double>("lat");
    QTest::addColumn<double>("altFt");
    QTest::addColumn<int>("cells");
    QTest::newRow("equator 500 ft 512") << 0.5 << 500.0 << 512;
    QTest::newRow("60N 300 ft 1024") << 60.0 << 300.0 << 1024;
    QTest::newRow("45S 900 ft 256") << -45.0 << 900.0 << 256;
}

void TestCoverage::flatSeaRadioHorizon()
{
    QFETCH(double, lat);
    QFETCH(double, altFt);
    QFETCH(int, cells);
    const std::string dir = tempDir("coverage_sea");
    const auto scene = Scene::fromFiles(flatSea(dir, lat, 10.0), {});
    CoverageRequest req;
    req.ownship = {lat, 10.0};
    req.altFt = altFt;
    req.cells = cells;
    const Coverage c = computeCoverage(*scene, req);
    // Oracle: the tangent from height H to a sphere of radius kR touches it at sqrt(2 kR H) (to
    // first order in H / kR, far below a cell here).
    const double H = altFt * 0.3048, kR = 4.0 / 3.0 * wgs84GaussianRadiusM(lat);
    const double horizon = std::sqrt(2 * kR * H);
    QVERIFY2(horizon < 40 * 1852.0 - 2000, "the case must put the horizon inside the disc");
    const double cell = c.geometry->pixelSizeM();
    long wrong = 0, seen = 0, hidden = 0;
    double lastSeen = 0, firstHidden = 1e300;
    for (int r = 0; r < cells; ++r)
        for (int k = 0; k < cells; ++k) {
            const std::uint8_t v = c.seen.at<std::uint8_t>(r, k);
            const double x = (k + 0.5 - cells / 2.0) * cell, y = (cells / 2.0 - r - 0.5) * cell, d = std::hypot(x, y);
            if (d > 40 * 1852.0) {
                if (v != kCoverageOutside) ++wrong;
                continue;
            }
            QVERIFY(v == 0 || v == 1);
            if (v == 1) {
                ++seen;
                lastSeen = std::max(lastSeen, d);
            } else {
                ++hidden;
                firstHidden = std::min(firstHidden, d);
            }
        }
    QCOMPARE(wrong, 0L);
    QVERIFY(seen > 0 && hidden > 0);
    qInfo("horizon sqrt(2kRH) %.0f m; last seen cell %.0f m, first hidden %.0f m; cell %.1f m", horizon, lastSeen, firstHidden, cell);
    QVERIFY2(std::abs(lastSeen - horizon) <= cell, "the farthest seen cell is within one cell of the horizon");
    QVERIFY2(std::abs(firstHidden - horizon) <= cell, "the nearest hidden cell is within one cell of the horizon");
    QCOMPARE(c.horizonM > 0, true);
    QVERIFY(std::abs(c.horizonM - horizon) < 1e-3 * horizon);
}

void TestCoverage::flatEarthSeesEverything()
{
    const std::string dir = tempDir("coverage_flat");
    const auto scene = Scene::fromFiles(flatSea(dir, 10, 10), {});
    CoverageRequest req;
    req.ownship = {10, 10};
    req.altFt = 300;
    req.cells = 256;
    req.curvature = false;
    const Coverage c = computeCoverage(*scene, req);
    QCOMPARE(c.seenFraction, 1.0);
}

void TestCoverage::refusesBadFields()
{
    const std::string dir = tempDir("coverage_bad");
    const auto scene = Scene::fromFiles(flatSea(dir, 10, 10), {});
    auto refusal = [&](CoverageRequest r) -> QString {
        try {
            computeCoverage(*scene, r);
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    };
    CoverageRequest ok;
    ok.ownship = {10, 10};
    ok.altFt = 1000;
    ok.cells = 64;
    QVERIFY(refusal(ok).isEmpty());
    CoverageRequest r = ok;
    r.radiusNmi = 41;
    QVERIFY2(refusal(r).contains("radiusNmi") && refusal(r).contains("41"), qPrintable(refusal(r)));
    r = ok;
    r.cells = 5000;
    QVERIFY2(refusal(r).contains("cells") && refusal(r).contains("5000"), qPrintable(refusal(r)));
    r = ok;
    r.altFt = -3;
    QVERIFY2(refusal(r).contains("ownship.altFt"), qPrintable(refusal(r)));
}

void TestCoverage::againstGdalViewshed_data()
{
    QTest::addColumn<QString>("dem");
    QTest::addColumn<double>("lat");
    QTest::addColumn<double>("lon");
    QTest::addColumn<double>("altFt");
    QTest::addColumn<double>("radiusNmi");
    QTest::addColumn<int>("cells");
    QTest::newRow("monaco from the sea 8000 ft")
        << "/vsizip/{DATA}/monaco/N43E007.hgt.zip/N43E007.hgt" << 43.60 << 7.45 << 8000.0 << 20.0 << 512;
    QTest::newRow("sao_tome 3000 ft") << "{DATA}/sao_tome/n00_e006_3arc_v2.dt1" << 0.10 << 6.40 << 3000.0 << 30.0 << 512;
    QTest::newRow("mt_hood 12000 ft") << "{DATA}/mt_hood/lf_elev_220_mt_hood_utm.tif" << 45.37 << -121.70 << 12000.0 << 6.0 << 400;
}

void TestCoverage::againstGdalViewshed()
{
    QFETCH(QString, dem);
    QFETCH(double, lat);
    QFETCH(double, lon);
    QFETCH(double, altFt);
    QFETCH(double, radiusNmi);
    QFETCH(int, cells);
    const QString data = sharedDataDir();
    QString demPath = dem;
    demPath.replace("{DATA}", data);
    const QString plain = QString(demPath).remove("/vsizip/").section(".zip", 0, 0) + (demPath.contains(".zip") ? ".zip" : "");
    if (data.isEmpty() || !QFileInfo::exists(plain)) SARSNAP_SKIP_NO_DATA(plain);
    if (QStandardPaths::findExecutable("gdal_viewshed").isEmpty() || QStandardPaths::findExecutable("gdalwarp").isEmpty())
        QSKIP("gdal_viewshed not installed (gdal-bin)");
    const QString cli = qEnvironmentVariable("SARSNAP_CLI");
    QVERIFY2(!cli.isEmpty(), "SARSNAP_CLI names sarsnap-cli");
    const QString dir = QString::fromStdString(tempDir("coverage_viewshed"));
    const QString cov = dir + "/cov.tif";
    QString log;
    const QString own = QString("%1,%2,%3").arg(lat, 0, 'f', 6).arg(lon, 0, 'f', 6).arg(altFt);
    QCOMPARE(runProcess(cli,
                        {"coverage", "--dem", demPath, "--ownship", own, "--radius", QString::number(radiusNmi), "--cells",
                         QString::number(cells), "--out", cov},
                        &log),
             0);
    const QString seenLine = log.section("seen", 1, 1).section("\n", 0, 0).trimmed();
    const Raster ours = readRaster(cov.toStdString());
    QCOMPARE(ours.w, cells);
    QVERIFY(ours.hasNoData && ours.noData == 255);

    // The referee's ground: the DEM warped onto exactly our cells and CRS (bilinear), then
    // gdal_viewshed from the ownship at its height above that ground.
    const QString wkt = dir + "/crs.wkt";
    std::ofstream(wkt.toStdString()) << ours.wkt;
    const double x0 = ours.gt[0], y1 = ours.gt[3], x1 = x0 + cells * ours.gt[1], y0 = y1 + cells * ours.gt[5];
    const QString warped = dir + "/ground.tif", vis = dir + "/vis.tif";
    QCOMPARE(runProcess("gdalwarp",
                        {"-q",
                         "-overwrite",
                         "-t_srs",
                         wkt,
                         "-te",
                         QString::number(x0, 'f', 6),
                         QString::number(y0, 'f', 6),
                         QString::number(x1, 'f', 6),
                         QString::number(y1, 'f', 6),
                         "-ts",
                         QString::number(cells),
                         QString::number(cells),
                         "-r",
                         "bilinear",
                         "-ot",
                         "Float32",
                         "-dstnodata",
                         "None",
                         demPath,
                         warped},
                        &log),
             0);
    const Raster ground = readRaster(warped.toStdString());
    QCOMPARE(ground.w, cells);
    // gdal_viewshed puts the observer on the cell holding (0, 0) and adds -oz to that cell's height.
    const int oc = static_cast<int>(std::floor((0 - x0) / ours.gt[1])), orow = static_cast<int>(std::floor((0 - y1) / ours.gt[5]));
    const double zObs = ground.v[static_cast<std::size_t>(orow) * cells + oc];
    const double oz = altFt * 0.3048 - zObs;
    QCOMPARE(runProcess("gdal_viewshed",
                        {"-q", "-ox", "0", "-oy", "0", "-oz", QString::number(oz, 'f', 3), "-tz", "0", "-cc", "0.75", "-md",
                         QString::number(radiusNmi * 1852.0, 'f', 1), warped, vis},
                        &log),
             0);
    const Raster ref = readRaster(vis.toStdString());
    QCOMPARE(ref.w, cells);

    // Cell by cell inside the radius, leaving out cells within one cell of a seen/hidden boundary
    // in either map, the outermost ring and the observer's own neighbourhood.
    auto oursAt = [&](int r, int c) { return ours.v[static_cast<std::size_t>(r) * cells + c]; };
    auto refAt = [&](int r, int c) { return ref.v[static_cast<std::size_t>(r) * cells + c] > 127 ? 1 : 0; };
    const double cell = ours.gt[1], R = radiusNmi * 1852.0;
    long counted = 0, agree = 0, all = 0, allAgree = 0;
    for (int r = 1; r + 1 < cells; ++r)
        for (int c = 1; c + 1 < cells; ++c) {
            const double x = (c + 0.5) * cell + x0, y = y1 - (r + 0.5) * cell, d = std::hypot(x, y);
            if (d > R - 2 * cell || d < 3 * cell) continue;
            QVERIFY(oursAt(r, c) == 0 || oursAt(r, c) == 1);
            ++all;
            const bool same = (oursAt(r, c) == 1) == (refAt(r, c) == 1);
            allAgree += same;
            bool edge = false;
            for (int dr = -1; dr <= 1 && !edge; ++dr)
                for (int dc = -1; dc <= 1 && !edge; ++dc)
                    edge = oursAt(r + dr, c + dc) != oursAt(r, c) || refAt(r + dr, c + dc) != refAt(r, c);
            if (edge) continue;
            ++counted;
            agree += same;
        }
    const double agreement = static_cast<double>(agree) / counted;
    qInfo("agreement with gdal_viewshed %.3f %% of %ld cells away from boundaries (%.3f %% of all %ld); ours seen %s", 100 * agreement,
          counted, 100.0 * allAgree / all, all, qPrintable(seenLine));
    QVERIFY2(counted > all / 2, "most cells are away from a boundary");
    QVERIFY2(agreement >= 0.995, qPrintable(QString("agreement %1 %").arg(100 * agreement)));
}

void TestCoverage::cliWritesAtomicallyAndRefusesInputs()
{
    const QString cli = qEnvironmentVariable("SARSNAP_CLI");
    QVERIFY(!cli.isEmpty());
    const QString dir = QString::fromStdString(tempDir("coverage_cli"));
    const QString dem = QString::fromStdString(flatSea(dir.toStdString(), 10, 10));
    QString log;
    // The DEM itself as the output: refused, the DEM untouched.
    const QByteArray before = [&] {
        QFile f(dem);
        f.open(QIODevice::ReadOnly);
        return f.readAll();
    }();
    QVERIFY(runProcess(cli, {"coverage", "--dem", dem, "--ownship", "10,10,500", "--out", dem}, &log) != 0);
    QVERIFY2(log.contains("sea.tif"), qPrintable(log));
    QFile f(dem);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    // A bad field is named.
    QVERIFY(runProcess(cli, {"coverage", "--dem", dem, "--ownship", "10,10,500", "--radius", "50", "--out", dir + "/c.tif"}, &log) != 0);
    QVERIFY2(log.contains("radiusNmi") && log.contains("50"), qPrintable(log));
    QVERIFY(!QFileInfo::exists(dir + "/c.tif"));
    // A good run leaves exactly the file, no temporaries, and it reads back.
    QCOMPARE(runProcess(cli, {"coverage", "--dem", dem, "--ownship", "10,10,500", "--cells", "128", "--out", dir + "/c.tif"}, &log), 0);
    QVERIFY(QFileInfo::exists(dir + "/c.tif"));
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden).size(), 2); // sea.tif and c.tif
    const Raster r = readRaster((dir + "/c.tif").toStdString());
    QCOMPARE(r.w, 128);
}

SARSNAP_TEST_MAIN(TestCoverage, QCoreApplication)
#include "test_coverage.moc"
