// The radial shadow engine's shortcuts against the full computation: features just
// outside the patch shading it (an analytic shadow length, and a patch twice the size that holds
// the features inside as the oracle), the intrapatch sweep skipped only where it would change
// nothing, intervening rays spaced to the DEM within 0.5 % of every ray traced, the far-shore
// pass against a direct walk of each column, and the row-order sweep (the default) against the
// radial sweep's per-pixel ray bins it replaces.
#include "PipelineFixtures.h"
#include "TestSupport.h"
#include "base/Kernel.h"
#include "patch/OuterFeatures.h"
#include "patch/PlanView.h"
#include "patch/RadialShadows.h"
#include "patch/RayCrossings.h"
#include "patch/RayFanLattice.h"
#include "patch/Shadows.h"
#include "patch/WavefrontSweep.h"
#include "sar/FarShore.h"
#include "scene/DefaultScene.h"
#include "sar/SnapshotPipeline.h"

#include <opencv2/imgproc.hpp>

#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <cstring>
#include <random>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

const LatLon kCentre{10.0, 20.0};
constexpr double kGround = 100.0;

std::shared_ptr<Scene> flatScene(const std::string& dir, const std::vector<std::string>& features)
{
    const std::string dem =
        writeDemFunction(dir + "/flat.tif", kCentre.latDeg, kCentre.lonDeg, 0.4, 0.001, [](double, double) { return kGround; });
    return Scene::fromFiles(dem, {writeGeoJson(dir + "/features.geojson", features)});
}

/// A lat/lon box around patch-frame rectangle [x0, x1] x [y0, y1] (metres) of g.
std::string boxAt(const PatchGeometry& g, double x0, double x1, double y0, double y1, double heightM)
{
    double s = 1e9, w = 1e9, n = -1e9, e = -1e9;
    for (double x : {x0, x1})
        for (double y : {y0, y1}) {
            const LatLon p = g.xyToLatLon(x, y);
            s = std::min(s, p.latDeg);
            n = std::max(n, p.latDeg);
            w = std::min(w, p.lonDeg);
            e = std::max(e, p.lonDeg);
        }
    return boxFeature(s, w, n, e, R"({"building":"yes","height":")" + std::to_string(static_cast<int>(heightM)) + R"("})");
}

SnapshotRequest flatEarthDefault(SnapshotRequest r)
{
    r.fidelity = Fidelity::Default;
    r.params.shadow = paramsFor(Fidelity::Default).shadow;
    r.params.shadow.curvature = false;
    return r;
}

/// Pixels within `radius` of a change in the mask.
cv::Mat nearEdge(const cv::Mat& m, int radius)
{
    cv::Mat lo, hi;
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1});
    cv::erode(m, lo, k);
    cv::dilate(m, hi, k);
    return lo != hi;
}

} // namespace

class TestShadowSweeps : public QObject {
    Q_OBJECT
private slots:
    void rowJustOutsideTheNearEdge();
    void featuresOutsideAgreeWithALargerPatch();
    void intrapatchSkipChangesNothing();
    void raysSpacedToTheDem();
    void fanLatticeWithinItsTolerance();
    void farShoreMatchesAColumnWalk();
    void rowOrderAgreesWithTheRayBins();
    void rowOrderIsThreadIndependent();
    void sunRowOrderAgreesWithTheRayBins();
    void rayCrossingsMatchTheirDefinition();
    void maskFilterMatchesFilter2D();
};

void TestShadowSweeps::rowJustOutsideTheNearEdge()
{
    const std::string dir = tempDir("outer_row");
    SnapshotRequest req = flatEarthDefault(analyticRequest(kCentre, 5, 0.0, 3000, 0.65, 256));
    const PatchGeometry g0(req.patch);
    const double half = g0.sideM() / 2, h = 20.0;
    // A row of buildings across the whole near edge, its far wall 10 m before the edge.
    const double wallFarY = -half - 10.0;
    const auto scene = flatScene(dir, {boxAt(g0, -half - 200, half + 200, wallFarY - 8.0, wallFarY, h)});
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    const PatchGeometry& g = *s.geometry;
    QCOMPARE(cv::countNonZero(s.planView->height), 0); // the buildings are outside the patch
    const int N = g.grid(), col = N / 2;
    int shadowRows = 0;
    for (int r = N - 1; r >= 0 && s.shadows->mask.at<std::uint8_t>(r, col) == 0; --r) ++shadowRows;
    // Flat earth: the far wall's top at distance Dw hides the ground out to Dw A / (A - h). The
    // wall's y is where its lat/lon box puts it: the box is drawn around the rectangle, so take
    // its far edge back from the box (the test placed it; the box may stand out by a fraction of
    // a metre where the frame is rotated against lat/lon).
    double x = 0, y = 0;
    g.pixelToXY(N - 0.5, col + 0.5, x, y);
    const double Dw = wallFarY - g.radarY(), A = g.radarAltM() - kGround;
    const double endY = g.radarY() + Dw * A / (A - h);
    const double expectedPx = (endY - (-half)) / g.pixelSizeM();
    qInfo("shadow from the row outside: %d px into the patch, analytic %.2f px (pixel %.2f m, %d features outside, frame %d px)",
          shadowRows, expectedPx, g.pixelSizeM(), s.shadows->outerFeatures, s.shadows->outerMarginPx);
    QVERIFY(expectedPx > 10);
    QVERIFY2(std::abs(shadowRows - expectedPx) <= 1.0, qPrintable(QString("%1 vs %2").arg(shadowRows).arg(expectedPx)));
    QVERIFY(s.shadows->outerFeatures >= 1);
}

void TestShadowSweeps::featuresOutsideAgreeWithALargerPatch()
{
    // Buildings in front of the near edge by a corner (their shadows enter through the near edge
    // and leave through the side edge) and one beside the patch (its shadow leans away from the
    // patch: in the line-of-sight-up frame the radar is at x = 0, so nothing beside the patch
    // can shade it). The oracle: a patch twice the side at the same pixel spacing, holding them
    // all inside, cropped to the small patch.
    const std::string dir = tempDir("outer_big");
    SnapshotRequest small = flatEarthDefault(analyticRequest(kCentre, 4, 0.0, 2000, 0.65, 256));
    const PatchGeometry g0(small.patch);
    const double half = g0.sideM() / 2;
    const auto scene =
        flatScene(dir, {boxAt(g0, -half - 30, -half + 40, -half - 60, -half - 40, 30),
                        boxAt(g0, half - 80, half - 50, -half - 25, -half - 5, 25), boxAt(g0, -half - 60, -half - 20, -50, 50, 40)});
    SnapshotRequest big = small;
    big.patch.scaleNmi *= 2;
    big.patch.grid *= 2;
    SnapshotPipeline a(scene), b(scene);
    const Snapshot s = a.run(small), t = b.run(big);
    const int N = small.patch.grid;
    const cv::Mat crop = t.shadows->mask(cv::Rect(N / 2, N / 2, N, N)).clone();
    const int shadowSmall = N * N - cv::countNonZero(s.shadows->mask), shadowBig = N * N - cv::countNonZero(crop);
    const cv::Mat differ = s.shadows->mask != crop;
    // Footprints: the plan view draws the larger patch's buildings (its own rasteriser), the
    // frame draws the small patch's (pixel centre inside); boundary pixels of either may differ.
    const cv::Mat far = differ & ~(nearEdge(crop, 1) | nearEdge(s.shadows->mask, 1));
    const int bigBuildingPx = cv::countNonZero(t.planView->height);
    qInfo("building pixels in the larger patch's plan view: %d (the three footprints cover %.0f px of area)", bigBuildingPx,
          (70.0 * 20 + 30 * 20 + 40 * 100) / (s.geometry->pixelSizeM() * s.geometry->pixelSizeM()));
    qInfo("small patch %d shadow px, the larger patch's crop %d; %d differ, %d of them more than a pixel from its shadow edges",
          shadowSmall, shadowBig, cv::countNonZero(differ), cv::countNonZero(far));
    QVERIFY(shadowBig > 100);
    QCOMPARE(cv::countNonZero(far), 0);
    // Without the frame the small patch would see none of it.
    const PlanView& pv = *s.planView;
    QCOMPARE(cv::countNonZero(pv.height), 0);
    const RadialShadowResult bare = radialShadows(*scene, *s.geometry, pv.elevation + pv.height, small.params.shadow);
    QCOMPARE(cv::countNonZero(bare.mask), N * N);
}

void TestShadowSweeps::intrapatchSkipChangesNothing()
{
    const std::string dir = tempDir("skip_hill");
    // A gentle hill (slopes under 6 %) seen from high up: skipped; the same hill seen from low:
    // swept. Either way the mask equals the full sweep's.
    auto hill = [](double lat, double lon) {
        const double dy = (lat - kCentre.latDeg) * 110600, dx = (lon - kCentre.lonDeg) * 109000;
        return kGround + 60.0 * std::exp(-(dx * dx + dy * dy) / (2 * 800.0 * 800.0));
    };
    const std::string dem = writeDemFunction(dir + "/hill.tif", kCentre.latDeg, kCentre.lonDeg, 0.3, 0.0005, hill);
    const auto scene = Scene::fromFiles(dem, {});
    for (double altFt : {30000.0, 1500.0}) {
        SnapshotRequest req = analyticRequest(kCentre, 6, 0.0, altFt, 1.3, 256);
        req.fidelity = Fidelity::Default;
        req.params.shadow = paramsFor(Fidelity::Default).shadow;
        const PatchGeometry g(req.patch);
        const PlanView pv = buildPlanView(*scene, g, req.params.planView);
        const cv::Mat surface = pv.elevation + pv.height;
        RadialOptions always;
        always.alwaysSweep = true;
        const RadialShadowResult fast = radialShadows(*scene, g, surface, req.params.shadow);
        const RadialShadowResult full = radialShadows(*scene, g, surface, req.params.shadow, nullptr, 0, 100, always);
        qInfo("%.0f ft: sweep %s, %d shadow px", altFt, fast.intrapatchSkipped ? "skipped" : "run",
              g.grid() * g.grid() - cv::countNonZero(full.mask));
        QCOMPARE(fast.intrapatchSkipped, altFt > 10000);
        QCOMPARE(cv::countNonZero(fast.mask != full.mask), 0);
        if (altFt < 10000) QVERIFY(cv::countNonZero(full.mask) < g.grid() * g.grid()); // the low radar sees the hill shade itself
    }
}

void TestShadowSweeps::raysSpacedToTheDem()
{
    // Ridges across the radar's path on a 3" DEM (about 90 m posts) and a patch of 2.4 m pixels.
    // Long ridges parallel to the near edge give horizons that change slowly across the rays:
    // most are interpolated. Ridges broken up across the path change them fast: the rays between
    // disagreeing neighbours are traced too. Either way within 0.5 % of every ray traced.
    for (bool broken : {false, true}) {
        const std::string dir = tempDir(broken ? "ray_stride_broken" : "ray_stride_long");
        auto ridges = [broken](double lat, double lon) {
            const double dy = (lat - kCentre.latDeg) * 110600, dx = (lon - kCentre.lonDeg) * 109000;
            return 200.0 + 150.0 * std::sin(dy / 700.0) * (broken ? std::cos(dx / 1300.0) : 1.0) + 0.02 * dx;
        };
        const std::string dem = writeDemFunction(dir + "/ridges.tif", kCentre.latDeg, kCentre.lonDeg, 0.4, 1.0 / 1200, ridges);
        const auto scene = Scene::fromFiles(dem, {});
        SnapshotRequest req = analyticRequest(kCentre, 10, 20.0, 3000, 1.3, 1024);
        const PatchGeometry g(req.patch);
        const PlanView pv = buildPlanView(*scene, g, req.params.planView);
        const cv::Mat surface = pv.elevation + pv.height;
        ShadowParams every = paramsFor(Fidelity::Default).shadow;
        const RadialShadowResult spaced = radialShadows(*scene, g, surface, every);
        // The same sweep with every ray traced: the stride only applies to raySamplesPerPost <= 1,
        // so trace every ray at that sampling by asking for a hair more.
        every.raySamplesPerPost = 1.0000001;
        const RadialShadowResult all = radialShadows(*scene, g, surface, every);
        const double N2 = static_cast<double>(g.grid()) * g.grid();
        const double pct = 100.0 * cv::countNonZero(spaced.mask != all.mask) / N2;
        qInfo("%s ridges: stride %d, %d of %d rays traced over the DEM: %.4f %% of pixels differ from every ray traced (%.1f %% shadow, %d "
              "px hidden by the intervening terrain)",
              broken ? "broken" : "long", spaced.rayStride, spaced.interveningRays, all.interveningRays, pct,
              100.0 * (N2 - cv::countNonZero(all.mask)) / N2, all.hiddenByIntervening);
        QVERIFY(spaced.rayStride > 4);
        QCOMPARE(all.rayStride, 1);
        QVERIFY(all.hiddenByIntervening > 1000); // the ridges outside do shade the patch
        if (!broken) QVERIFY(spaced.interveningRays * 3 < all.interveningRays);
        QVERIFY2(pct < 0.5, qPrintable(QString::number(pct)));
    }
}

void TestShadowSweeps::fanLatticeWithinItsTolerance()
{
    // The intervening rays' knots from the fan's lattice (patch/RayFanLattice.h) against the exact
    // projection, at points all over the fan from the radar to the near edge: 40 nmi at 10 N on a
    // 3" DEM, and 75 N (meridians converging fast) at 25 nmi, squinted.
    struct Case {
        double lat, rangeNmi, bearingDeg;
    };
    for (const Case c : {Case{10.0, 40, 20.0}, Case{75.0, 25, 60.0}}) {
        const LatLon centre{c.lat, 20.0};
        const std::string dir = tempDir("fan_lattice");
        const double halfDeg = c.lat > 45 ? 1.2 : 0.8;
        const std::string demPath =
            writeDemFunction(dir + "/dem.tif", centre.latDeg, centre.lonDeg, halfDeg, 1.0 / 1200, [](double, double) { return 100.0; });
        const auto scene = Scene::fromFiles(demPath, {});
        const PatchGeometry g(analyticRequest(centre, c.rangeNmi, c.bearingDeg, 15000, 2.6, 256).patch);
        const Dem& dem = *scene->dems().front();
        const double ox = g.radarX(), oy = g.radarY(), half = g.sideM() / 2;
        const RayFanLattice fan(g, dem, ox, oy, 16 * dem.postSpacingM());
        cv::RNG rng(3);
        double worst = 0;
        int held = 0;
        for (int k = 0; k < 4000; ++k) {
            // A point of the wedge from the radar to the near edge.
            const double t = rng.uniform(0.0, 1.0), ex = rng.uniform(-half, half);
            const double x = ox + t * (ex - ox), y = oy + t * (-half - oy);
            double lc = 0, lr = 0, ec = 0, er = 0;
            QVERIFY(dem.toPost(g.xyToLatLon(x, y), ec, er));
            if (!fan.post(x, y, lc, lr)) continue;
            ++held;
            worst = std::max({worst, std::abs(lc - ec), std::abs(lr - er)});
        }
        qInfo("%.0f N, %.0f nmi: %d cells (%d projected exactly), %d of 4000 points from the lattice, worst %.2e posts", c.lat, c.rangeNmi,
              fan.cells(), fan.failedCells(), held, worst);
        QVERIFY(held > 3000);
        QVERIFY2(worst < RayFanLattice::kTolerancePosts, qPrintable(QString::number(worst)));
        double col = 0, row = 0;
        QVERIFY(!fan.post(0, half, col, row));       // beyond the near edge: not the lattice's
        QVERIFY(!fan.post(ox, oy - 1000, col, row)); // behind the radar
    }
}

void TestShadowSweeps::farShoreMatchesAColumnWalk()
{
    cv::RNG rng(7);
    cv::Mat water(300, 300, CV_8U), refl(300, 300, CV_32F);
    for (int r = 0; r < 300; ++r)
        for (int c = 0; c < 300; ++c) {
            // Blobs of water with ragged shores, and some low-reflectivity land that counts as water.
            water.at<std::uint8_t>(r, c) = std::sin(r / 9.0) * std::cos(c / 13.0) + rng.uniform(-0.3, 0.3) > 0.4;
            refl.at<float>(r, c) = static_cast<float>(rng.uniform(0.0, 60.0));
        }
    FarShoreParams p;
    p.enabled = true;
    p.pixels = 3;
    const cv::Mat m = farShoreMask(water, refl, p);
    cv::Mat expect(300, 300, CV_8U, cv::Scalar(0));
    auto isWater = [&](int r, int c) { return water.at<std::uint8_t>(r, c) != 0 || refl.at<float>(r, c) <= p.waterThreshold + 0.5f; };
    for (int c = 0; c < 300; ++c)
        for (int r = 299; r >= 1; --r) {
            if (!isWater(r, c) || isWater(r - 1, c)) continue;
            for (int k = 0; k < p.pixels && r - 1 - k >= 0 && !isWater(r - 1 - k, c); ++k) expect.at<std::uint8_t>(r - 1 - k, c) = 1;
        }
    QVERIFY(cv::countNonZero(expect) > 1000);
    QCOMPARE(cv::countNonZero(m != expect), 0);
}

namespace {

struct SweepCase {
    const char* name;
    double rangeNmi, bearingDeg, altFt, scaleNmi;
    int grid;
};

/// The row-order sweep against the radial sweep with its per-pixel ray bins on the same rays and
/// surface: pixels that differ, and those of them more than a pixel from the bins' shadow edges;
/// and each against the reference preset's sweep settings on that surface.
struct SweepComparison {
    double differPct = 0;                        ///< rows against bins
    int far = 0;                                 ///< of those, more than a pixel from the bins' shadow edges
    int shadowPx = 0;                            ///< bins
    double rowsVsFinePct = 0, binsVsFinePct = 0; ///< each against the fine sweep (every ray, quarter-pixel steps)
};

SweepComparison compareSweeps(const Scene& scene, LatLon centre, const SweepCase& c)
{
    SnapshotRequest req = analyticRequest(centre, c.rangeNmi, c.bearingDeg, c.altFt, c.scaleNmi, c.grid);
    const PatchGeometry g(req.patch);
    if (!wavefrontApplies(g, false, g.radarY())) qFatal("%s: the radar is not beyond the near edge", c.name);
    const PlanView pv = buildPlanView(scene, g, req.params.planView);
    const cv::Mat surface = pv.elevation + pv.height;
    ShadowParams rows = paramsFor(Fidelity::Default).shadow, bins = rows;
    if (rows.sweep != SweepKind::Wavefront) qFatal("the default preset no longer sweeps in row order");
    bins.sweep = SweepKind::Radial;
    OuterFeatures outer = outerFeatureTops(scene, g, surface);
    RadialOptions opt;
    opt.outer = &outer;
    const RadialShadowResult a = radialShadows(scene, g, surface, rows, nullptr, 0, 100, opt);
    const RadialShadowResult b = radialShadows(scene, g, surface, bins, nullptr, 0, 100, opt);
    const cv::Mat differ = a.mask != b.mask;
    const double N2 = static_cast<double>(g.grid()) * g.grid();
    SweepComparison out;
    out.differPct = 100.0 * cv::countNonZero(differ) / N2;
    const cv::Mat farMask = differ & ~nearEdge(b.mask, 1);
    out.far = cv::countNonZero(farMask);
    out.shadowPx = static_cast<int>(N2) - cv::countNonZero(b.mask);
    const RadialShadowResult fine = radialShadows(scene, g, surface, paramsFor(Fidelity::Reference).shadow, nullptr, 0, 100, opt);
    out.rowsVsFinePct = 100.0 * cv::countNonZero(a.mask != fine.mask) / N2;
    out.binsVsFinePct = 100.0 * cv::countNonZero(b.mask != fine.mask) / N2;
    return out;
}

/// The row order's bounds against the bins and the fine sweep (rowOrderAgreesWithTheRayBins
/// says why these): at most `maxDifferPct` of the pixels differ from the bins, at most 1 in
/// 10,000 more than a pixel from the bins' shadow edges, and against the fine sweep under 0.5 %
/// and at most twice the bins' disagreement plus 0.02 %.
void checkSweepBounds(const QString& name, const SweepComparison& r, int grid, double maxDifferPct)
{
    qInfo("%s: %d shadow px (bins); %.4f %% of pixels differ, %d more than a pixel from a shadow edge; against the fine sweep: rows %.4f "
          "%%, bins %.4f %%",
          qPrintable(name), r.shadowPx, r.differPct, r.far, r.rowsVsFinePct, r.binsVsFinePct);
    QVERIFY2(r.differPct <= maxDifferPct, qPrintable(name + ": " + QString::number(r.differPct)));
    QVERIFY2(r.far <= static_cast<double>(grid) * grid / 10000, qPrintable(name + ": " + QString::number(r.far)));
    QVERIFY2(r.rowsVsFinePct <= 0.5 && r.rowsVsFinePct <= 2 * r.binsVsFinePct + 0.02,
             qPrintable(name + QString(": %1 vs %2").arg(r.rowsVsFinePct).arg(r.binsVsFinePct)));
}

} // namespace

void TestShadowSweeps::rowOrderAgreesWithTheRayBins()
{
    // The same rays, the same horizon per ray, samples at the row lines and half-way instead of
    // every half pixel of distance, each pixel judged on its ray at the row instead of at its
    // distance: shadow edges move by a fraction of a pixel, and where the line of sight grazes a
    // slope a pixel's tangent and its horizon are equal to within the sampling, so isolated pixels
    // there flip either way. Bounds: at most 0.25 % of the pixels differ from the bins, at most 1
    // in 10,000 more than a pixel from the bins' shadow edges, and against the fine sweep (every
    // ray traced, quarter-pixel steps: the reference preset's settings) under the 0.5 % the default preset promises
    // and at most twice the bins' disagreement plus 0.02 % (measured: 1.4 to 1.7 times; moving
    // the last sample before a pixel closer to it did not change that).
    auto check = [](const char* name, const SweepComparison& r, int grid) {
        QVERIFY(r.shadowPx > 0);
        checkSweepBounds(name, r, grid, 0.25);
    };
    const auto def = Scene::loadManifest(defaultSceneManifest());
    const LatLon centre = def->defaults().patchCenter;
    const SweepCase cases[] = {{"default scene 20 nmi 1.3 nmi 1024", 20, 60, 25000, 1.3, 1024},
                               {"default scene 5 nmi 2.6 nmi 512 low", 5, 200, 3000, 2.6, 512},
                               {"default scene 40 nmi 0.65 nmi 256", 40, 300, 40000, 0.65, 256}};
    for (const SweepCase& c : cases) {
        check(c.name, compareSweeps(*def, centre, c), c.grid);
        if (QTest::currentTestFailed()) return;
    }
    SARSNAP_REQUIRE_DATA("monaco/monaco.osm.gz");
    const std::string data = dataDir_.toStdString();
    const auto monaco = Scene::fromFiles("/vsizip/" + data + "/monaco/N43E007.hgt.zip/N43E007.hgt", {data + "/monaco/monaco.osm.gz"});
    for (const SweepCase& c : {SweepCase{"Monaco OSM 12 nmi 8000 ft 1.3 nmi 1024", 12, 0, 8000, 1.3, 1024},
                               SweepCase{"Monaco OSM 3 nmi 1500 ft 0.65 nmi 512", 3, 30, 1500, 0.65, 512}}) {
        const SweepComparison r = compareSweeps(*monaco, {43.737, 7.423}, c);
        if (QTest::currentTestFailed()) return;
        QVERIFY(r.shadowPx > 1000);
        check(c.name, r, c.grid);
        if (QTest::currentTestFailed()) return;
    }
}

void TestShadowSweeps::rowOrderIsThreadIndependent()
{
    const auto def = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req = analyticRequest(def->defaults().patchCenter, 8, 120, 6000, 2.6, 1024);
    const PatchGeometry g(req.patch);
    const PlanView pv = buildPlanView(*def, g, req.params.planView);
    const cv::Mat surface = pv.elevation + pv.height;
    const ShadowParams p = paramsFor(Fidelity::Default).shadow;
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const RadialShadowResult one = radialShadows(*def, g, surface, p);
    cv::setNumThreads(4);
    const RadialShadowResult four = radialShadows(*def, g, surface, p);
    cv::setNumThreads(threads);
    QVERIFY(g.grid() * g.grid() - cv::countNonZero(one.mask) > 1000);
    QCOMPARE(cv::countNonZero(one.mask != four.mask), 0);
    QCOMPARE(one.hiddenByIntervening, four.hiddenByIntervening);
    QCOMPARE(one.intrapatchSamples, four.intrapatchSamples);
}

void TestShadowSweeps::sunRowOrderAgreesWithTheRayBins()
{
    // The same engine for the sun (sensors' sun shadows): parallel rays, swept in the light's
    // direction over the rows, or over the transposed patch when the light runs closer to the
    // rows. Azimuths all round (every case of direction and transposition), low and high sun;
    // the bounds of the radar's case but 0.5 % against the bins (a low sun's long shadows; its
    // half-degree disc blurs their ends by more), and the same mask on one thread as on all.
    const auto def = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req = analyticRequest(def->defaults().patchCenter, 10, 45, 10000, 2.6, 512);
    const PatchGeometry g(req.patch);
    const PlanView pv = buildPlanView(*def, g, req.params.planView);
    const cv::Mat surface = pv.elevation + pv.height;
    ShadowParams rows = paramsFor(Fidelity::Default).shadow, bins = rows, fine = paramsFor(Fidelity::Reference).shadow;
    rows.kFactor = bins.kFactor = fine.kFactor = 1.0;
    bins.sweep = SweepKind::Radial;
    const double N2 = static_cast<double>(g.grid()) * g.grid();
    for (double elevation : {8.0, 35.0})
        for (double azimuth : {20.0, 70.0, 115.0, 160.0, 205.0, 250.0, 295.0, 340.0}) {
            const VisibilitySource sun = VisibilitySource::sunAt(g, azimuth, elevation);
            const RadialShadowResult a = visibilityMask(*def, g, surface, sun, rows);
            const RadialShadowResult b = visibilityMask(*def, g, surface, sun, bins);
            const RadialShadowResult f = visibilityMask(*def, g, surface, sun, fine);
            SweepComparison r;
            const cv::Mat differ = a.mask != b.mask;
            r.differPct = 100.0 * cv::countNonZero(differ) / N2;
            r.far = cv::countNonZero(differ & ~nearEdge(b.mask, 1));
            r.rowsVsFinePct = 100.0 * cv::countNonZero(a.mask != f.mask) / N2;
            r.binsVsFinePct = 100.0 * cv::countNonZero(b.mask != f.mask) / N2;
            r.shadowPx = static_cast<int>(N2) - cv::countNonZero(b.mask);
            QVERIFY(r.shadowPx > 100);
            checkSweepBounds(QString("sun at %1 deg, %2 deg up").arg(azimuth).arg(elevation), r, g.grid(), 0.5);
            if (QTest::currentTestFailed()) return;
            if (azimuth == 115.0 && elevation == 8.0) {
                const int threads = cv::getNumThreads();
                cv::setNumThreads(1);
                const RadialShadowResult one = visibilityMask(*def, g, surface, sun, rows);
                cv::setNumThreads(threads);
                QCOMPARE(cv::countNonZero(one.mask != a.mask), 0);
            }
        }
}

// The sweep's inner loops (patch/RayCrossings.h) against the plain loops that define them, to
// the bit: rays spaced as the sweep spaces them (neighbours under a pixel apart, the windowed
// loads) and spread wider (read pixel by pixel), columns past both ends (clamped), rows as short
// as the window and shorter, any start and end of the run, with and without the join; and the
// judging of a row's columns by their rays.
void TestShadowSweeps::rayCrossingsMatchTheirDefinition()
{
    qInfo("ray crossings vectorised in this build: %s", rayCrossingsVectorised() ? "yes (AVX-512)" : "no (plain loops)");
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    long compared = 0;
    for (int n : {1024, 257, 17, 16, 9, 2}) {
        std::vector<float> a(static_cast<std::size_t>(n)), b(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            a[i] = static_cast<float>(400 * unit(rng) - 50);
            b[i] = static_cast<float>(400 * unit(rng) - 50);
        }
        for (double spread : {0.3, 0.95, 1.7, 2.5}) { // columns between neighbouring rays
            const int rays = n + 40;
            std::vector<double> slope(static_cast<std::size_t>(rays)), length(slope.size()), invLength(slope.size());
            const double dy = 5000 + 20000 * unit(rng);
            for (int k = 0; k < rays; ++k) {
                // Column uo + slope dy runs from 10 before the row to past its end.
                const double a0 = (-10.0 + k * spread) / dy;
                slope[static_cast<std::size_t>(k)] = a0;
                length[static_cast<std::size_t>(k)] = std::sqrt(1 + a0 * a0);
                invLength[static_cast<std::size_t>(k)] = 1 / length[static_cast<std::size_t>(k)];
            }
            RayLine line{slope.data(), length.data(), invLength.data(), 0.25 * unit(rng), dy, 1 / dy, dy / 1.7e7, 7600};
            for (int trial = 0; trial < 20; ++trial) {
                const int ka = static_cast<int>(unit(rng) * rays / 3), kb = std::min(rays, ka + static_cast<int>(unit(rng) * rays));
                // Horizons and previous tangents within 5 % of the tangents here, so that the joins
                // take either side.
                std::vector<double> T0(slope.size()), H0(slope.size());
                exact::tangentsAlong(line, 0, rays, a.data(), n, T0.data());
                for (std::size_t k = 0; k < T0.size(); ++k) {
                    H0[k] = T0[k] * (0.95 + 0.1 * unit(rng));
                    T0[k] *= 0.95 + 0.1 * unit(rng);
                }
                std::vector<double> T1 = T0, T2 = T0, H1 = H0, H2 = H0;
                tangentsAlong(line, ka, kb, a.data(), n, T1.data());
                exact::tangentsAlong(line, ka, kb, a.data(), n, T2.data());
                QVERIFY2(std::memcmp(T1.data(), T2.data(), T1.size() * sizeof(double)) == 0,
                         qPrintable(QString("tangentsAlong differs: n %1, spread %2, rays %3..%4").arg(n).arg(spread).arg(ka).arg(kb)));
                const bool join = trial % 2 == 0;
                horizonsBetween(line, ka, kb, join, a.data(), b.data(), n, T0.data(), H1.data());
                exact::horizonsBetween(line, ka, kb, join, a.data(), b.data(), n, T0.data(), H2.data());
                QVERIFY2(std::memcmp(H1.data(), H2.data(), H1.size() * sizeof(double)) == 0,
                         qPrintable(QString("horizonsBetween differs: n %1, spread %2, rays %3..%4, join %5")
                                        .arg(n)
                                        .arg(spread)
                                        .arg(ka)
                                        .arg(kb)
                                        .arg(join)));
                compared += std::max(0, kb - ka);
            }
        }
    }
    // The judging of a row's columns: rays denser and sparser than the columns, columns past the
    // rays at both ends, any run of crossing rays.
    long judged = 0;
    for (int rays : {1100, 300, 17, 12}) {
        std::vector<double> T(static_cast<std::size_t>(rays)), H(T.size()), E(T.size());
        for (int trial = 0; trial < 200; ++trial) {
            for (std::size_t k = 0; k < T.size(); ++k) {
                T[k] = 0.2 + 0.01 * unit(rng);
                // Some on the horizon, some within its tolerance, the rest either side.
                H[k] = k % 4 == 0 ? T[k] : k % 4 == 1 ? T[k] - 0.5e-12 : 0.2 + 0.01 * unit(rng);
                E[k] = 0.2 + 0.01 * unit(rng);
            }
            const double kPerColumn = 0.4 + 2.0 * unit(rng), kAt0 = -20 + 40 * unit(rng);
            const int ka = static_cast<int>(unit(rng) * rays / 2), kb = std::min(rays - 1, ka + static_cast<int>(unit(rng) * rays));
            const int lo = static_cast<int>(unit(rng) * 50), hi = lo + static_cast<int>(unit(rng) * rays);
            std::vector<std::uint8_t> m1(static_cast<std::size_t>(hi) + 1, 7), m2 = m1;
            const int h1 = judgeColumns(lo, hi, kAt0, kPerColumn, rays - 1, ka, kb, T.data(), H.data(), E.data(), m1.data());
            const int h2 = exact::judgeColumns(lo, hi, kAt0, kPerColumn, rays - 1, ka, kb, T.data(), H.data(), E.data(), m2.data());
            QCOMPARE(h1, h2);
            QVERIFY2(
                m1 == m2,
                qPrintable(
                    QString("judgeColumns differs: %1 rays, columns %2..%3, %4 rays a column").arg(rays).arg(lo).arg(hi).arg(kPerColumn)));
            judged += hi - lo;
        }
    }
    qInfo("%ld ray samples and %ld columns compared", compared, judged);
    QVERIFY(compared > 20000 && judged > 50000);
}

// The shadow mask's low-pass (base/Kernel.h filterMask) against cv::filter2D on the mask as
// floats, to the bit: the preset's 3 x 3 box, the largest box it sums itself (7 x 7), thin and
// even-sized boxes, a single tap, on masks of any density and odd sizes; and the kernels and
// masks it hands to filter2D itself (unequal taps, the request's largest box 9 x 15, a value
// other than 0 and 1).
void TestShadowSweeps::maskFilterMatchesFilter2D()
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto box = [](int r, int c, double v) { return normalizedKernel(r, c, std::vector<double>(static_cast<std::size_t>(r * c), v), "k"); };
    std::vector<cv::Mat> kernels = {box(3, 3, 1.0), box(9, 15, 1.0), box(1, 5, 2.0), box(4, 2, 0.3),
                                    box(1, 1, 1.0), box(7, 3, 1.0),  box(7, 7, 1.0)};
    kernels.push_back(normalizedKernel(3, 3, {1, 2, 1, 2, 4, 2, 1, 2, 1}, "k")); // unequal taps: filter2D
    for (const cv::Size size : {cv::Size(1024, 1024), cv::Size(37, 19), cv::Size(1, 40), cv::Size(40, 1), cv::Size(2, 2)})
        for (double density : {0.0, 0.03, 0.5, 0.97, 1.0})
            for (const cv::Mat& k : kernels) {
                cv::Mat mask(size, CV_8U);
                for (int r = 0; r < mask.rows; ++r)
                    for (int c = 0; c < mask.cols; ++c) mask.at<std::uint8_t>(r, c) = unit(rng) < density ? 1 : 0;
                for (bool other : {false, true}) {
                    if (other) mask.at<std::uint8_t>(mask.rows / 2, mask.cols / 2) = 2; // not a 0/1 mask: filter2D
                    cv::Mat mf, want;
                    mask.convertTo(mf, CV_32F);
                    cv::filter2D(mf, want, CV_32F, k, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
                    const cv::Mat got = filterMask(mask, k);
                    QCOMPARE(got.type(), CV_32F);
                    QCOMPARE(got.size(), want.size());
                    bool same = true;
                    for (int r = 0; r < want.rows && same; ++r) same = std::memcmp(got.ptr(r), want.ptr(r), want.cols * sizeof(float)) == 0;
                    QVERIFY2(same, qPrintable(QString("differs from filter2D: %1 x %2 mask, density %3, kernel %4 x %5%6")
                                                  .arg(size.height)
                                                  .arg(size.width)
                                                  .arg(density)
                                                  .arg(k.rows)
                                                  .arg(k.cols)
                                                  .arg(other ? ", a value of 2" : "")));
                }
            }
}

SARSNAP_TEST_MAIN(TestShadowSweeps, QCoreApplication)
#include "test_shadow_sweeps.moc"
