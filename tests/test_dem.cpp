// DEM reading: real DTED and SRTM through GDAL, void filling and fallback, the sea rule,
// bilinear interpolation, block-wise reads across a mosaic, clear errors for bad files.
#include "scene/Dem.h"
#include "base/Error.h"
#include "TestSupport.h"

#include <QFileInfo>
#include <QTest>

#include <optional>

#include <gdal_priv.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace sarsnap::core;
using namespace sarsnap::test;

class TestDem : public QObject {
    Q_OBJECT
private slots:
    void saoTomeDtedOpens();
    void saoTomeIsAnIslandInTheSea();
    void monacoHgtThroughVsizip();
    void mtHoodProjectedPostValues();
    void bilinearIsExactOnAPlane();
    void feetAreMetresEverywhere();
    void smallVoidFilledLargeVoidFallsBack();
    void allVoidIsAnError();
    void corruptAndTruncatedFilesNameTheFile();
    void mosaicTraceReadsOnlyCrossedBlocks();
    void geographicDemAcrossTheAntimeridian();
    void samplerRunsMatchPointSamples();
    void boundAheadCoversWhatLiesAhead();
};

void TestDem::saoTomeDtedOpens()
{
    SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
    const std::string path = (dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1").toStdString();
    const auto dem = Dem::open(path);
    QCOMPARE(dem->width(), 1201);
    QCOMPARE(dem->height(), 1201);
    QVERIFY(dem->geographic());
    QVERIFY(std::abs(dem->geoTransform()[1] * 3600 - 3.0) < 1e-9); // 3 arc-seconds
    QVERIFY(std::abs(-dem->geoTransform()[5] * 3600 - 3.0) < 1e-9);
    const DemScan scan = scanDem(path);
    // The data README: 0.28 % voids in the mountains.
    const double voidPct = 100.0 * scan.voidPosts / (1201.0 * 1201.0);
    QVERIFY2(voidPct > 0.2 && voidPct < 0.35, qPrintable(QString::number(voidPct)));
    QVERIFY(scan.maxM > 1900 && scan.maxM < 2100);
    // Read every post: every void is handled; in the mountains they are small and get filled.
    std::int64_t filled = 0, fallback = 0;
    for (int r = 0; r < 1201; ++r)
        for (int c = 0; c < 1201; ++c) {
            PostState st;
            const float v = dem->post(c, r, &st);
            QVERIFY(std::isfinite(v));
            QVERIFY(v > -100 && v < 2100);
            filled += st == PostState::Filled;
            fallback += st == PostState::Fallback;
        }
    QCOMPARE(filled + fallback, scan.voidPosts);
    // With the default 32-post span every void region is filled but the largest, which spans 61
    // posts (1278 posts, about 5 km across): that one takes the fallback elevation, flagged.
    QCOMPARE(fallback, std::int64_t(1278));
    QCOMPARE(filled, scan.voidPosts - 1278);
    QCOMPARE(dem->stats().filledVoidPosts, filled);
}

void TestDem::saoTomeIsAnIslandInTheSea()
{
    SARSNAP_REQUIRE_DATA("sao_tome/n00_e006_3arc_v2.dt1");
    const auto dem = Dem::open((dataDir_ + "/sao_tome/n00_e006_3arc_v2.dt1").toStdString());
    QVERIFY(!dem->isSea({0.25, 6.6})); // Pico de São Tomé area
    QVERIFY(dem->isSea({0.9, 6.1}));   // open ocean, north-west
    QVERIFY(dem->isSea({0.02, 6.98})); // near the south-east corner
    // The island's land: elevation > 0 somewhere, sea covers most of the tile.
    int sea = 0, n = 0;
    for (double lat = 0.01; lat < 1; lat += 0.02)
        for (double lon = 6.01; lon < 7; lon += 0.02, ++n) sea += dem->isSea({lat, lon});
    QVERIFY2(sea > 0.8 * n && sea < n, qPrintable(QString("%1 of %2 sea").arg(sea).arg(n)));
}

void TestDem::monacoHgtThroughVsizip()
{
    SARSNAP_REQUIRE_DATA("monaco/N43E007.hgt.zip");
    const auto dem = Dem::open(("/vsizip/" + dataDir_ + "/monaco/N43E007.hgt.zip/N43E007.hgt").toStdString());
    QCOMPARE(dem->width(), 1201);
    QCOMPARE(dem->height(), 1201);
    QVERIFY(dem->isSea({43.5, 7.5}));   // Ligurian Sea
    QVERIFY(!dem->isSea({43.95, 7.3})); // Maritime Alps
    const auto alps = dem->sample({43.95, 7.3});
    QVERIFY(alps.onDem && alps.elevationM > 200);
}

void TestDem::mtHoodProjectedPostValues()
{
    SARSNAP_REQUIRE_DATA("mt_hood/lf_elev_220_mt_hood_utm.tif");
    const std::string path = (dataDir_ + "/mt_hood/lf_elev_220_mt_hood_utm.tif").toStdString();
    const auto dem = Dem::open(path);
    QVERIFY(!dem->geographic());
    QVERIFY(std::abs(dem->postSpacingM() - 30.0) < 0.5);
    // At a post centre the bilinear sample equals the post value (through UTM <-> WGS84).
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER));
    for (auto [c, r] : {std::pair{100, 100}, {500, 400}, {900, 700}}) {
        float raw = 0;
        QCOMPARE(ds->GetRasterBand(1)->RasterIO(GF_Read, c, r, 1, 1, &raw, 1, 1, GDT_Float32, 0, 0), CE_None);
        const LatLon p = dem->fromPost(c, r);
        const auto s = dem->sample(p);
        QVERIFY(s.onDem);
        QVERIFY2(std::abs(s.elevationM - raw) < 0.01, qPrintable(QString("%1 vs %2").arg(s.elevationM).arg(raw)));
    }
}

void TestDem::bilinearIsExactOnAPlane()
{
    const std::string dir = tempDir("dem_plane");
    const int W = 50, H = 40;
    const double gt[6] = {10.0, 0.001, 0, 20.0, 0, -0.001};
    std::vector<float> v(W * H);
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) v[r * W + c] = static_cast<float>(100 + 2.0 * c - 3.0 * r);
    writeRaster(dir + "/plane.tif", W, H, gt, 4326, v);
    const auto dem = Dem::open(dir + "/plane.tif");
    for (double fc : {0.0, 3.25, 17.5, 48.9})
        for (double fr : {0.0, 1.75, 20.3, 38.99}) {
            const LatLon p = {20.0 - (fr + 0.5) * 0.001, 10.0 + (fc + 0.5) * 0.001};
            const auto s = dem->sample(p);
            QVERIFY(s.onDem && !s.fallback);
            QVERIFY2(std::abs(s.elevationM - (100 + 2.0 * fc - 3.0 * fr)) < 1e-3,
                     qPrintable(QString("%1 at %2,%3").arg(s.elevationM).arg(fc).arg(fr)));
        }
    const auto off = dem->sample({19.0, 10.025});
    QVERIFY(!off.onDem && off.fallback);
    QCOMPARE(off.elevationM, 0.0);
}

void TestDem::feetAreMetresEverywhere()
{
    // A DEM stored in feet with a scale and offset: 1000 ft + 2 x value. Dem::open and scanDem
    // (which scene info and the elevation range use) must both read metres, scale and offset
    // applied.
    const std::string dir = tempDir("dem_feet");
    const int W = 20, H = 20;
    const double gt[6] = {10.0, 0.001, 0, 20.0, 0, -0.001};
    std::vector<float> v(W * H);
    for (int i = 0; i < W * H; ++i) v[i] = static_cast<float>(i); // 0..399
    const std::string path = dir + "/feet.tif";
    writeRaster(path, W, H, gt, 4326, v);
    {
        GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_UPDATE));
        QVERIFY(ds);
        GDALRasterBand* b = ds->GetRasterBand(1);
        b->SetUnitType("ft");
        b->SetScale(2.0);
        b->SetOffset(1000.0);
    }
    // Expected, typed: min (1000 + 0) ft = 304.8 m, max (1000 + 798) ft = 548.0304 m.
    const DemScan scan = scanDem(path);
    QVERIFY2(std::abs(scan.minM - 304.8) < 1e-6, qPrintable(QString::number(scan.minM)));
    QVERIFY2(std::abs(scan.maxM - 548.0304) < 1e-6, qPrintable(QString::number(scan.maxM)));
    const auto dem = Dem::open(path);
    const auto s = dem->sample({20.0 - 0.5 * 0.001, 10.0 + 0.5 * 0.001}); // post (0, 0)
    QVERIFY2(std::abs(s.elevationM - 304.8) < 1e-4, qPrintable(QString::number(s.elevationM)));
    QVERIFY2(std::abs(dem->overviewMaxM() - 548.0304) < 1e-3, qPrintable(QString::number(dem->overviewMaxM())));
}

void TestDem::smallVoidFilledLargeVoidFallsBack()
{
    const std::string dir = tempDir("dem_voids");
    const int W = 100, H = 100;
    const double gt[6] = {0.0, 0.001, 0, 1.0, 0, -0.001};
    const double nd = -32767;
    std::vector<float> v(W * H);
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) v[r * W + c] = static_cast<float>(500 + c);
    for (int r = 10; r < 13; ++r)
        for (int c = 20; c < 23; ++c) v[r * W + c] = nd; // 3x3: small
    for (int r = 50; r < 90; ++r)
        for (int c = 50; c < 90; ++c) v[r * W + c] = nd; // 40x40: large
    writeRaster(dir + "/voids.tif", W, H, gt, 4326, v, &nd);
    VoidPolicy pol;
    pol.maxFillSpanPosts = 16;
    pol.fallbackElevationM = -5.0;
    const auto dem = Dem::open(dir + "/voids.tif", pol);
    PostState st;
    const float f = dem->post(21, 11, &st);
    QCOMPARE(st, PostState::Filled);
    QVERIFY2(std::abs(f - 521.0f) < 1.0f, qPrintable(QString::number(f))); // between neighbours 519 and 523
    QCOMPARE(dem->post(70, 70, &st), -5.0f);
    QCOMPARE(st, PostState::Fallback);
    QCOMPARE(dem->post(30, 30, &st), 530.0f);
    QCOMPARE(st, PostState::Valid);
    const auto s = dem->sample(dem->fromPost(70, 70));
    QVERIFY(s.fallback && s.onDem);
    const auto ds = dem->stats();
    QCOMPARE(ds.filledVoidPosts, std::int64_t(9));
    QCOMPARE(ds.fallbackVoidPosts, std::int64_t(1600));
}

void TestDem::allVoidIsAnError()
{
    const std::string dir = tempDir("dem_allvoid");
    const double gt[6] = {0.0, 0.001, 0, 1.0, 0, -0.001};
    const double nd = -32767;
    writeRaster(dir + "/void.tif", 20, 20, gt, 4326, std::vector<float>(400, -32767.0f), &nd);
    try {
        Dem::open(dir + "/void.tif");
        QFAIL("an all-void DEM must be refused");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("void.tif") && QString(e.what()).contains("void"), e.what());
    }
}

void TestDem::corruptAndTruncatedFilesNameTheFile()
{
    const std::string dir = tempDir("dem_corrupt");
    {
        std::ofstream(dir + "/garbage.dt1") << "this is not a DEM at all";
    }
    // A real GeoTIFF cut in half.
    const double gt[6] = {0.0, 0.001, 0, 1.0, 0, -0.001};
    std::vector<float> v(300 * 300, 42.0f);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i % 977);
    writeRaster(dir + "/full.tif", 300, 300, gt, 4326, v);
    std::filesystem::copy_file(dir + "/full.tif", dir + "/truncated.tif");
    std::filesystem::resize_file(dir + "/truncated.tif", std::filesystem::file_size(dir + "/full.tif") / 2);
    for (const std::string name : {"garbage.dt1", "truncated.tif", "missing.tif"}) {
        // The truncated GeoTIFF opens; reading its missing half, libtiff and GDAL report the short
        // read (CE_Failure) before Dem turns it into an InputError naming the file. The other two
        // are refused without a GDAL error.
        std::optional<ExpectGdalFailure> shortRead;
        if (name == "truncated.tif") shortRead.emplace("TIFFReadEncodedStrip|IReadBlock failed");
        try {
            const auto dem = Dem::open(dir + "/" + name);
            // A truncated file may open; reading the missing half must then fail clearly.
            for (int r = 0; r < 300; r += 50) dem->post(150, r);
            QFAIL(qPrintable(QString::fromStdString(name) + " must be refused"));
        } catch (const InputError& e) {
            QVERIFY2(QString(e.what()).contains(QString::fromStdString(name)), e.what());
        }
    }
}

void TestDem::mosaicTraceReadsOnlyCrossedBlocks()
{
    // 4 x 4 tiles of 600 x 600 posts in a VRT: 2400 x 2400 posts, 10 x 10 blocks of 256.
    const std::string vrt = writeTileMosaic(tempDir("dem_mosaic"), [](int ty, int tx, int, int) { return 100.0f * (ty * 4 + tx); });
    const auto dem = Dem::open(vrt);
    QCOMPARE(dem->width(), 2400);
    const auto before = dem->stats().blocksRead;
    // A west-east trace along row 1000 (block row 3) sampled every post: 10 blocks, and the
    // bilinear neighbour row 1001 is in the same block row.
    for (int c = 0; c < 2399; ++c) dem->sample(dem->fromPost(c + 0.3, 1000.2));
    QCOMPARE(dem->stats().blocksRead - before, std::int64_t(10));
    // The tile values come through: tile (ty=1, tx=2) holds 600.
    QCOMPARE(dem->sample(dem->fromPost(1500, 900)).elevationM, 600.0);
}

void TestDem::geographicDemAcrossTheAntimeridian()
{
    const std::string dir = tempDir("dem_antimeridian");
    // Longitudes 179.5 .. 180.5 stored as one raster: queries at -179.8 must wrap onto it.
    const double gt[6] = {179.5, 0.01, 0, 10.0, 0, -0.01};
    std::vector<float> v(100 * 100);
    for (int r = 0; r < 100; ++r)
        for (int c = 0; c < 100; ++c) v[r * 100 + c] = static_cast<float>(c);
    writeRaster(dir + "/am.tif", 100, 100, gt, 4326, v);
    const auto dem = Dem::open(dir + "/am.tif");
    const auto east = dem->sample({9.5, -179.795}); // = 180.205: column 70
    QVERIFY(east.onDem);
    QVERIFY2(std::abs(east.elevationM - 70.0) < 1e-6, qPrintable(QString::number(east.elevationM)));
    const auto west = dem->sample({9.5, 179.895});
    QVERIFY(std::abs(west.elevationM - 39.0) < 1e-6);
}

void TestDem::samplerRunsMatchPointSamples()
{
    // DemSampler::atMany against at(), bit for bit, on rays that cross block edges (256 posts),
    // leave the raster, pass a large void (fallback posts) and carry NaN coordinates.
    const std::string dir = tempDir("dem_runs");
    const int W = 700, H = 600;
    const double gt[6] = {0.0, 0.001, 0, 1.0, 0, -0.001};
    const double nd = -32767;
    std::vector<float> v(W * H);
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) v[r * W + c] = static_cast<float>(300 + 80 * std::sin(c / 37.0) * std::cos(r / 23.0) + 0.1 * c);
    for (int r = 400; r < 460; ++r)
        for (int c = 100; c < 180; ++c) v[r * W + c] = nd;
    writeRaster(dir + "/runs.tif", W, H, gt, 4326, v, &nd);
    VoidPolicy pol;
    pol.maxFillSpanPosts = 8;
    const auto dem = Dem::open(dir + "/runs.tif", pol);
    DemSampler many(*dem), one(*dem);
    std::vector<double> col(300), row(300);
    std::vector<ElevationSample> got(300);
    int fallback = 0, off = 0;
    for (int ray = 0; ray < 60; ++ray) {
        const double a = ray * 0.11, c0 = -20 + ray * 12.0, r0 = -10 + ray * 9.5;
        for (int k = 0; k < 300; ++k) {
            col[k] = c0 + k * 2.3 * std::cos(a);
            row[k] = r0 + k * 2.3 * std::sin(a);
        }
        if (ray % 7 == 3) col[ray] = std::nan("");
        many.atMany(300, col.data(), row.data(), got.data());
        for (int k = 0; k < 300; ++k) {
            const ElevationSample want =
                std::isfinite(col[k]) ? one.at(col[k], row[k]) : ElevationSample{pol.fallbackElevationM, false, true};
            QVERIFY2(got[k].elevationM == want.elevationM && got[k].onDem == want.onDem && got[k].fallback == want.fallback,
                     qPrintable(QString("ray %1 sample %2 at (%3, %4): %5 against %6")
                                    .arg(ray)
                                    .arg(k)
                                    .arg(col[k])
                                    .arg(row[k])
                                    .arg(got[k].elevationM, 0, 'g', 17)
                                    .arg(want.elevationM, 0, 'g', 17)));
            fallback += want.fallback && want.onDem;
            off += !want.onDem;
        }
    }
    QVERIFY(fallback > 0); // the rays did cross the void
    QVERIFY(off > 0);      // and left the raster
    // These rays step 2.3 posts a sample (a real ray steps one) and many leave the raster, so runs
    // of 64 often span a block edge or the raster's: about 40 % go through the loop here.
    QVERIFY2(many.vectorisedSamples() > 60 * 300 / 4, qPrintable(QString::number(many.vectorisedSamples())));
    // A run wholly inside the void's block (block row 1, column 0) across the void: the
    // vectorised loop with the fallback flag, the same as at().
    DemSampler inVoid(*dem);
    for (int k = 0; k < 64; ++k) {
        col[k] = 60.3 + k * 2.1;
        row[k] = 430.7 + k * 0.2;
    }
    inVoid.atMany(64, col.data(), row.data(), got.data());
    QCOMPARE(inVoid.vectorisedSamples(), 64L);
    int inVoidFallback = 0;
    for (int k = 0; k < 64; ++k) {
        const ElevationSample want = one.at(col[k], row[k]);
        QVERIFY(got[k].elevationM == want.elevationM && got[k].onDem == want.onDem && got[k].fallback == want.fallback);
        inVoidFallback += want.fallback;
    }
    QVERIFY(inVoidFallback > 10 && inVoidFallback < 64);
}

void TestDem::boundAheadCoversWhatLiesAhead()
{
    // The early stop's bound (Dem::BoundAhead): from any point of a segment, at least every post
    // a bilinear read further along it touches, and once past a 900 m spike halfway along the
    // first segment (and two 32-post cells of margin), below it again (so that a ray can stop).
    const std::string dir = tempDir("dem_ahead");
    const int W = 400, H = 300;
    const double gt[6] = {0.0, 0.001, 0, 1.0, 0, -0.001};
    std::vector<float> v(W * H);
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c)
            v[r * W + c] = static_cast<float>(100 + 50 * std::sin(c / 11.0) * std::sin(r / 7.0) + (c == 197 && r == 148) * 900);
    writeRaster(dir + "/ahead.tif", W, H, gt, 4326, v);
    const auto dem = Dem::open(dir + "/ahead.tif");
    for (const auto& [c0, r0, c1, r1] : {std::array<double, 4>{5, 7, 390, 290}, std::array<double, 4>{390.5, 12, 3, 250.2}}) {
        const Dem::BoundAhead ahead = dem->boundAhead(c0, r0, c1, r1);
        for (int q = 0; q <= 50; ++q) {
            const double t0 = q / 50.0, qc = c0 + t0 * (c1 - c0), qr = r0 + t0 * (r1 - r0);
            double highest = -1e300;
            for (double t = t0; t <= 1.0; t += 0.0005) {
                const int c = static_cast<int>(c0 + t * (c1 - c0)), r = static_cast<int>(r0 + t * (r1 - r0));
                for (int dr = 0; dr <= 1; ++dr)
                    for (int dc = 0; dc <= 1; ++dc) highest = std::max(highest, static_cast<double>(dem->post(c + dc, r + dr)));
            }
            const double bound = ahead.from(qc, qr);
            QVERIFY2(bound >= highest, qPrintable(QString("at %1: bound %2 below %3").arg(t0).arg(bound).arg(highest)));
            if (c0 == 5 && t0 > 0.75) QVERIFY2(bound < 500, qPrintable(QString::number(bound)));
        }
        // A point of unknown position (NaN post coordinates): the whole segment's bound.
        QCOMPARE(ahead.from(std::nan(""), std::nan("")), dem->maxElevationAlong(c0, r0, c1, r1));
    }
}

SARSNAP_TEST_MAIN(TestDem, QCoreApplication)
#include "test_dem.moc"
