// Hard cases: each a named test; none may crash, hang or put NaN/Inf in any layer, and
// bad requests get clear errors naming the value.
#include "scene/DefaultScene.h"
#include "base/Error.h"
#include "base/Units.h"
#include "PipelineFixtures.h"
#include "sar/SnapshotPipeline.h"
#include "TestSupport.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

void expectFinite(const Snapshot& s)
{
    const std::pair<const char*, cv::Mat> layers[] = {
        {"elevation", s.planView->elevation},
        {"height", s.planView->height},
        {"reflectivity", s.planView->reflectivity},
        {"smoothed shadow", s.shadows->smoothed},
        {"I.N", s.incidence->iDotN},
        {"incidence", s.incidence->incidence},
        {"image", s.incidence->image},
        {"prenoise", s.prenoise},
        {"noisy", s.noisy},
    };
    for (const auto& [name, m] : layers) QVERIFY2(cv::checkRange(m, true, nullptr, -1e7, 1e7), name);
    QVERIFY(std::isfinite(s.depressionMinDeg) && std::isfinite(s.depressionMaxDeg));
}

void expectError(const std::shared_ptr<Scene>& scene, const SnapshotRequest& r, const char* mustName)
{
    SnapshotPipeline pipe(scene);
    try {
        pipe.run(r);
        QFAIL(qPrintable(QString("no error; expected one naming %1").arg(mustName)));
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains(mustName), e.what());
    }
}

std::shared_ptr<Scene> flatScene(const std::string& dir, LatLon c, double h, double half = 0.8)
{
    return Scene::fromFiles(writeDemFunction(dir + "/flat.tif", c.latDeg, c.lonDeg, half, 0.002, [h](double, double) { return h; }), {});
}

/// The request with a preset applied exactly as shipped (reference included: supersampled plan
/// view, rays at half-post spacing).
SnapshotRequest withFidelity(SnapshotRequest r, Fidelity f)
{
    r.fidelity = f;
    applyFidelity(f, r.params);
    return r;
}

} // namespace

class TestHardCases : public QObject {
    Q_OBJECT
private slots:
    void radarDirectlyAbovePatchCentre();
    void grazingIncidenceOverTheSea();
    void patchBeyondTheRadioHorizon();
    void ownshipBelowTheTerrain();
    void patchAcrossTheAntimeridian();
    void patchNearThePole();
    void voidsAlongRaysAndPatchOnVoid();
    void verticalCliff();
    void featureTallerThanTheRadar();
    void heavyOversamplingAndCoarseGrid();
    void raysStopWhenTheyCanNoLongerRise();
    void onlyBlocksUnderTheRaysAreRead();
    void degenerateParameters();
    void determinismAcrossRunsAndThreads();
};

void TestHardCases::radarDirectlyAbovePatchCentre()
{
    const LatLon c{30, 30};
    const auto scene = flatScene(tempDir("hard_above"), c, 200);
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference, Fidelity::Report1989}) {
        SnapshotRequest r = withFidelity(analyticRequest(c, 0, 0, 10000, 1.3, 256), f);
        r.patch.ownship.position = c;
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(r);
        expectFinite(s);
        QVERIFY2(cv::countNonZero(s.shadows->mask) > 0.99 * 256 * 256, fidelityName(f).c_str()); // flat: lit
        QVERIFY(s.depressionMaxDeg > 80);
    }
}

void TestHardCases::grazingIncidenceOverTheSea()
{
    // Default scene: ownship at 500 ft over the sea, patch 37 nmi east on the ridges.
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    const LatLon own{47.23, -40.47};
    QVERIFY(scene->isSea(own));
    SnapshotRequest r;
    r.patch.center = geodesicDirect(own, 90, nmiToM(37));
    r.patch.scaleNmi = 2.6;
    r.patch.grid = 256;
    r.patch.ownship = {own, 500, 0};
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(r, f));
        expectFinite(s);
        qInfo("%s: depression %.3f .. %.3f deg, %.1f %% shadow", fidelityName(f).c_str(), s.depressionMinDeg, s.depressionMaxDeg,
              100.0 * s.shadows->shadowedPixels / (256 * 256));
        QVERIFY(s.depressionMinDeg < 0.3);
        QVERIFY(s.shadows->shadowedPixels > 0.2 * 256 * 256); // valleys below the horizon
        QVERIFY(s.shadows->shadowedPixels < 256 * 256);       // peaks above it
    }
}

void TestHardCases::patchBeyondTheRadioHorizon()
{
    // Flat land at 10 m, radar at 500 ft: the 4/3-earth horizon is sqrt(2 kR (H - h)) away; the
    // patch straddles it, so its far part is shadowed by the Earth itself.
    const LatLon c{20, 50};
    const auto scene = flatScene(tempDir("hard_horizon"), c, 10, 0.9);
    SnapshotRequest r = analyticRequest(c, 26.6, 0, 500, 2.6, 256);
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(r, f));
        expectFinite(s);
        const PatchGeometry& g = *s.geometry;
        const double dh = std::sqrt(2 * g.effectiveRadiusM(EarthModel{}) * (g.radarAltM() - 10));
        int firstShadow = -1;
        for (int row = 255; row >= 0; --row)
            if (!s.shadows->mask.at<std::uint8_t>(row, 128)) {
                firstShadow = row;
                break;
            }
        QVERIFY(firstShadow > 0 && firstShadow < 255);
        const double d = g.groundRangeOfRowM(firstShadow);
        qInfo("%s: horizon %.1f m, first shadowed row at %.1f m", fidelityName(f).c_str(), dh, d);
        QVERIFY2(std::abs(d - dh) < 3 * g.pixelSizeM(), qPrintable(QString("%1 vs %2").arg(d).arg(dh)));
        for (int row = firstShadow; row >= 0; --row) QCOMPARE(s.shadows->mask.at<std::uint8_t>(row, 128), std::uint8_t(0));
    }
}

void TestHardCases::ownshipBelowTheTerrain()
{
    const LatLon c{30, 30};
    const auto scene = flatScene(tempDir("hard_below"), c, 1000);
    expectError(scene, analyticRequest(c, 10, 0, 3000, 1.3, 128), "below the terrain"); // 914 m < 1000 m
}

void TestHardCases::patchAcrossTheAntimeridian()
{
    // A DEM from 179.5 to 180.5 E; elevation rises linearly with the unwrapped longitude.
    const std::string dir = tempDir("hard_antimeridian");
    auto f = [](double lat, double lonU) { return 100.0 + 2000.0 * (lonU - 179.5) + 10.0 * (lat + 16.5); };
    const std::string dem = writeDemFunction(dir + "/am.tif", -16.5, 180.0, 0.5, 0.002, f);
    const auto scene = Scene::fromFiles(dem, {});
    const LatLon c{-16.5, 179.995};
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(analyticRequest(c, 20, 90, 20000, 2.6, 256));
    expectFinite(s);
    QCOMPARE(s.planView->fallbackFraction, 0.0);
    double worst = 0;
    bool west = false, east = false;
    for (int r = 0; r < 256; r += 15)
        for (int col = 0; col < 256; col += 15) {
            const LatLon p = s.geometry->pixelToLatLon(r + 0.5, col + 0.5);
            const double lonU = p.lonDeg < 0 ? p.lonDeg + 360 : p.lonDeg;
            west |= p.lonDeg > 0;
            east |= p.lonDeg < 0;
            worst = std::max(worst, std::abs(s.planView->elevation.at<float>(r, col) - f(p.latDeg, lonU)));
        }
    QVERIFY(west && east); // the patch really straddles 180
    QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
}

void TestHardCases::patchNearThePole()
{
    // A geographic DEM from 88.5 N to the pole (the top row of posts at 90 N); elevation falls
    // linearly with the distance from the pole. The patch, 0.6 nmi from the pole, covers it.
    const std::string dir = tempDir("hard_pole");
    const double step = 0.002;
    const int rows = static_cast<int>(1.5 / step) + 1, cols = static_cast<int>(360 / 0.05) + 1;
    std::vector<float> v(static_cast<std::size_t>(rows) * cols);
    auto f = [](double lat) { return 100.0 + 500.0 * (90.0 - lat); };
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) v[static_cast<std::size_t>(r) * cols + c] = static_cast<float>(f(90.0 - r * step));
    const double gt[6] = {-180.0 - 0.025, 0.05, 0, 90.0 + step / 2, 0, -step};
    writeRaster(dir + "/pole.tif", cols, rows, gt, 4326, v);
    const auto scene = Scene::fromFiles(dir + "/pole.tif", {});
    const LatLon c{89.99, 0.0};
    for (Fidelity fi : {Fidelity::Default, Fidelity::Reference}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(analyticRequest(c, 10, 0, 20000, 1.3, 256), fi));
        expectFinite(s);
        QVERIFY(s.planView->exactLatticeCells > 0); // interpolation near the pole was refused
        double worst = 0;
        for (int r = 0; r < 256; r += 9)
            for (int col = 0; col < 256; col += 9) {
                const LatLon p = s.geometry->pixelToLatLon(r + 0.5, col + 0.5);
                worst = std::max(worst, std::abs(s.planView->elevation.at<float>(r, col) - f(p.latDeg)));
            }
        // Bilinear across 0.05 degree longitude cells near the pole: the function is linear in
        // latitude only, so interpolation in longitude adds nothing; 0.1 m allows float storage.
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
    }
}

void TestHardCases::voidsAlongRaysAndPatchOnVoid()
{
    const std::string dir = tempDir("hard_voids");
    const LatLon c{10, 10};
    // Flat 300 m land with a large void (0.2 x 0.2 deg) south of the patch, on the rays from a
    // radar 15 nmi south, and a second void covering the patch's west half.
    const double nd = -32767;
    const int n = 801;
    const double step = 0.001, north = c.latDeg + 0.4, west = c.lonDeg - 0.4;
    std::vector<float> v(static_cast<std::size_t>(n) * n);
    for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col) {
            const double lat = north - r * step, lon = west + col * step;
            const bool voidOnRays = lat > c.latDeg - 0.2 && lat < c.latDeg - 0.05 && std::abs(lon - c.lonDeg) < 0.1;
            const bool voidOnPatch = std::abs(lat - c.latDeg) < 0.03 && lon > c.lonDeg - 0.03 && lon < c.lonDeg;
            v[static_cast<std::size_t>(r) * n + col] = voidOnRays || voidOnPatch ? static_cast<float>(nd) : 300.0f;
        }
    const double gt[6] = {west - step / 2, step, 0, north + step / 2, 0, -step};
    writeRaster(dir + "/voids.tif", n, n, gt, 4326, v, &nd);
    TerrainOptions t;
    t.seaRule = false;
    t.voids.fallbackElevationM = 0;
    const auto scene = Scene::fromFiles(dir + "/voids.tif", {}, t);
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference, Fidelity::Report1989}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(analyticRequest(c, 15, 0, 10000, 2.6, 256), f));
        expectFinite(s);
        qInfo("%s: %.1f %% of the patch on fallback elevation", fidelityName(f).c_str(), 100 * s.planView->fallbackFraction);
        QVERIFY(s.planView->fallbackFraction > 0.3 && s.planView->fallbackFraction < 0.7);
    }
    // A patch entirely on void is an error, not a silent sea-level patch.
    SnapshotPipeline pipe(scene);
    try {
        pipe.run(analyticRequest({c.latDeg, c.lonDeg - 0.015}, 10, 0, 10000, 0.65, 128));
        QFAIL("a patch on void must be refused");
    } catch (const InputError& e) {
        QVERIFY2(QString(e.what()).contains("void"), e.what());
    }
}

void TestHardCases::verticalCliff()
{
    // 1,000 m between adjacent posts: a plateau to the south (radar side) drops to a plain.
    const std::string dir = tempDir("hard_cliff");
    const LatLon c{0, 0};
    const std::string dem = writeDemFunction(dir + "/cliff.tif", c.latDeg, c.lonDeg, 0.6, 0.001,
                                             [](double lat, double) { return lat < -0.0105 ? 1100.0 : 100.0; });
    const auto scene = Scene::fromFiles(dem, {});
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(analyticRequest(c, 10, 0, 30000, 2.6, 256), f));
        expectFinite(s);
        const PatchGeometry& g = *s.geometry;
        // Shadow beyond the cliff edge: about 1000 D / (A - 1100) metres on flat earth.
        int edge = -1, end = -1;
        for (int r = 255; r > 0; --r) {
            if (edge < 0 && s.planView->elevation.at<float>(r, 128) < 1099 &&
                s.planView->elevation.at<float>(r + 1 < 256 ? r + 1 : r, 128) >= 1099)
                edge = r;
            if (edge >= 0 && r < edge && s.shadows->mask.at<std::uint8_t>(r, 128)) {
                end = r;
                break;
            }
        }
        QVERIFY(edge > 0 && end > 0);
        const double D = g.groundRangeOfRowM(edge), A = g.radarAltM();
        const double expected = 1000 * D / (A - 1100);
        const double got = (edge - end) * g.pixelSizeM();
        qInfo("%s: cliff shadow %.0f m, flat-earth estimate %.0f m", fidelityName(f).c_str(), got, expected);
        QVERIFY(std::abs(got - expected) < 0.1 * expected + 2 * 111.0); // within the DEM's 111 m post ramp
        QVERIFY(*std::min_element(s.incidence->iDotN.begin<float>(), s.incidence->iDotN.end<float>()) >= -1.0f);
    }
}

void TestHardCases::featureTallerThanTheRadar()
{
    const std::string dir = tempDir("hard_tower");
    const LatLon c{5, 5};
    const std::string dem = writeDemFunction(dir + "/flat.tif", c.latDeg, c.lonDeg, 0.5, 0.002, [](double, double) { return 50.0; });
    const auto scene = Scene::fromFiles(
        dem, {writeGeoJson(dir + "/tower.geojson", {boxFeature(c.latDeg - 0.0005, c.lonDeg - 0.0005, c.latDeg + 0.0005, c.lonDeg + 0.0005,
                                                               R"({"building":"yes","height":"1500"})")})});
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference, Fidelity::Report1989}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(analyticRequest(c, 8, 0, 2000, 1.3, 256), f)); // 610 m radar
        expectFinite(s);
        // Everything behind the tower, to the far edge, is hidden.
        QCOMPARE(s.shadows->mask.at<std::uint8_t>(0, 128), std::uint8_t(0));
        QCOMPARE(s.shadows->mask.at<std::uint8_t>(255, 128), std::uint8_t(1));
    }
}

void TestHardCases::heavyOversamplingAndCoarseGrid()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest r;
    r.patch.center = scene->defaults().patchCenter;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.scaleNmi = 0.65;
    r.patch.grid = 4096; // 0.29 m pixels over 3" (63 m) posts
    {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(r);
        expectFinite(s);
        qInfo("grid 4096 at 0.65 nmi: %.0f ms", s.totalMs);
    }
    r.patch.scaleNmi = 2.6;
    r.patch.grid = 64;
    for (Fidelity f : {Fidelity::Default, Fidelity::Reference, Fidelity::Report1989}) {
        SnapshotPipeline pipe(scene);
        expectFinite(pipe.run(withFidelity(r, f)));
    }
}

void TestHardCases::raysStopWhenTheyCanNoLongerRise()
{
    // A 900 m ridge 2 km in front of a radar at 3,000 ft (914 m) over 100 m land: past it no
    // terrain can come below its tangent, so the rays stop there and the patch is all shadow.
    const std::string dir = tempDir("hard_earlystop");
    const LatLon c{20, 20};
    const double ridgeLat = c.latDeg - (10 * 1852.0 - 2000.0) / 110700.0;
    const std::string dem = writeDemFunction(dir + "/ridge.tif", c.latDeg, c.lonDeg, 0.4, 0.001,
                                             [&](double lat, double) { return std::abs(lat - ridgeLat) < 0.002 ? 900.0 : 100.0; });
    const auto scene = Scene::fromFiles(dem, {});
    for (Fidelity f : {Fidelity::Default, Fidelity::Fast}) {
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(withFidelity(analyticRequest(c, 10, 0, 3000, 1.3, 128), f));
        expectFinite(s);
        qInfo("%s: %d of %d intervening samples skipped", fidelityName(f).c_str(), s.shadows->intervening.skipped,
              s.shadows->intervening.skipped + s.shadows->intervening.samples);
        QVERIFY(s.shadows->intervening.skipped > 0);
        QCOMPARE(s.shadows->shadowedPixels, 128 * 128);
    }
}

void TestHardCases::onlyBlocksUnderTheRaysAreRead()
{
    // A 10 x 10-block mosaic (4 x 4 tiles); the radar 40 nmi south-west of a patch near the
    // north-east corner: the fan of rays crosses a diagonal band of blocks, not the whole mosaic.
    const std::string vrt = writeTileMosaic(tempDir("hard_blocks"), [](int, int, int, int c) { return static_cast<float>(100 + c * 0.1); });
    const auto scene = Scene::fromFiles(vrt, {});
    const LatLon c{1.75, 1.75};
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(analyticRequest(c, 39, 45, 20000, 2.6, 256));
    expectFinite(s);
    const auto read = scene->dems().front()->stats().blocksRead;
    qInfo("blocks read for a 39 nmi diagonal trace and its patch: %lld of 100", static_cast<long long>(read));
    QVERIFY2(read <= 30, qPrintable(QString::number(read)));
}

void TestHardCases::degenerateParameters()
{
    const LatLon c{30, 30};
    const auto scene = flatScene(tempDir("hard_params"), c, 100);
    const SnapshotRequest base = analyticRequest(c, 10, 0, 10000, 1.3, 128);
    SnapshotRequest r = base;
    r.patch.scaleNmi = 0;
    expectError(scene, r, "scaleNmi");
    r.patch.scaleNmi = -1;
    expectError(scene, r, "scaleNmi");
    r = base;
    r.patch.grid = 0;
    expectError(scene, r, "grid");
    r.patch.grid = -5;
    expectError(scene, r, "grid");
    r = base;
    r.patch.ownship.altFt = 0;
    expectError(scene, r, "altFt");
    r.patch.ownship.altFt = -100;
    expectError(scene, r, "altFt");
    r = base;
    r.params.shadow.smoothKernel.assign(9, 0.0);
    expectError(scene, r, "shadow.smoothKernel");
    r = base;
    r.patch.ownship.headingDeg = 45; // squint 45: the small blur kernel is used
    r.params.blur.smallKernel.assign(4, 0.0);
    expectError(scene, r, "blur.smallKernel");
    r = base;
    r.params.incidence.tlu = {0.0, std::numeric_limits<double>::quiet_NaN(), 1.0};
    expectError(scene, r, "incidence.tlu");
    r = base;
    r.mode = "hyperspectral";
    expectError(scene, r, "hyperspectral");
    r = base;
    r.params.noise.sigma = -3; // only -1 means "the mode's sigma": other negatives are refused
    expectError(scene, r, "noise.sigma");
    r.params.noise.sigma = -1;
    r.mode = "map";
    SnapshotPipeline pipe(scene);
    QVERIFY(pipe.run(r).sigma > 0);
}

void TestHardCases::determinismAcrossRunsAndThreads()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest r;
    r.patch.center = scene->defaults().patchCenter;
    r.patch.ownship = scene->defaults().ownship;
    r.patch.grid = 256;
    r = withFidelity(r, Fidelity::Reference);
    std::vector<cv::Mat> runs;
    for (int threads : {1, 2, 2}) {
        cv::setNumThreads(threads);
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(r);
        cv::Mat all;
        cv::Mat parts[] = {s.image, s.shadows->mask};
        cv::hconcat(parts, 2, all);
        runs.push_back(all.clone());
        cv::Mat f[] = {s.noisy, s.planView->elevation, s.incidence->iDotN};
        cv::Mat fl;
        cv::hconcat(f, 3, fl);
        runs.push_back(fl.clone());
    }
    cv::setNumThreads(-1);
    for (std::size_t i = 2; i < runs.size(); ++i) {
        const cv::Mat &a = runs[i % 2], &b = runs[i];
        QVERIFY(std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0);
    }
}

QTEST_GUILESS_MAIN(TestHardCases)
#include "test_hardcases.moc"
