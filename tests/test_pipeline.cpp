// The snapshot pipeline against analytic and statistical expectations: wall shadows on
// flat and curved earth, flat-ground incidence, ridge rays, tilted planes, far shore, blur
// choice, Rayleigh noise, gain, the GeoTIFF georeference and determinism across threads.
#include "scene/DefaultScene.h"
#include "base/Error.h"
#include "base/Units.h"
#include "output/SnapshotWriter.h"
#include "PipelineFixtures.h"
#include "sar/Blur.h"
#include "sar/Gain.h"
#include "sar/Noise.h"
#include "sar/RequestValidation.h"
#include "sar/SnapshotPipeline.h"
#include "TestSupport.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <opencv2/core.hpp>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

const LatLon kCentre{10.0, 20.0};
constexpr double kGround = 100.0;        // flat terrain, metres (above 0 so the sea rule stays out)
constexpr double kMPerDegLat = 110608.0; // at 10 N, close enough to place features

std::shared_ptr<Scene> flatScene(const std::string& dir, const std::vector<std::string>& features)
{
    const std::string dem =
        writeDemFunction(dir + "/flat.tif", kCentre.latDeg, kCentre.lonDeg, 0.4, 0.001, [](double, double) { return kGround; });
    if (features.empty()) return Scene::fromFiles(dem, {});
    return Scene::fromFiles(dem, {writeGeoJson(dir + "/features.geojson", features)});
}

SnapshotRequest exactShadows(SnapshotRequest r, bool curvature)
{
    r.params.shadow.rays = 0;
    r.params.shadow.intrapatchGrid = 0;
    r.params.shadow.reportDistance = false;
    r.params.shadow.curvature = curvature;
    return r;
}

/// First row (from the near edge) with feature height in the centre column, and the shadow run
/// beyond the wall's far side.
void wallAndShadow(const Snapshot& s, int col, int& wallTopRow, int& shadowRows)
{
    const cv::Mat& h = s.planView->height;
    const cv::Mat& m = s.shadows->mask;
    wallTopRow = -1;
    for (int r = h.rows - 1; r >= 0; --r)
        if (h.at<float>(r, col) > 0) wallTopRow = r; // keeps the farthest wall row
        else if (wallTopRow >= 0) break;
    shadowRows = 0;
    for (int r = wallTopRow - 1; r >= 0 && m.at<std::uint8_t>(r, col) == 0; --r) ++shadowRows;
}

/// 4/3 of WGS84's Gaussian radius sqrt(MN) at 10 N (6358035.7490 m), from the closed form with
/// a = 6378137 m and f = 1/298.257223563 evaluated in 40-digit decimal arithmetic: typed, not
/// taken from the code under test.
constexpr double kEffectiveRadius10NM = 8477380.9986;

/// Where the ray from a radar at altitude H (MSL) over the top of a wall (height h on ground at
/// elevation g, ground distance D from the radar) meets the ground again, as a ground distance
/// from the radar: exact circle geometry on the effective sphere of radius Re (ground distance d
/// is the angle d / Re), the line intersected with the ground circle of radius Re + g; no
/// small-angle or parabolic approximation.
double curvedShadowEndM(double Re, double H, double g, double h, double D)
{
    const double px = 0, py = Re + H;
    const double tw = D / Re, rw = Re + g + h;
    const double wx = rw * std::sin(tw), wy = rw * std::cos(tw);
    const double n = std::hypot(wx - px, wy - py), ux = (wx - px) / n, uy = (wy - py) / n;
    const double rg = Re + g, pu = px * ux + py * uy;
    const double lambda = -pu - std::sqrt(pu * pu - (px * px + py * py) + rg * rg); // first meeting
    return Re * std::atan2(px + lambda * ux, py + lambda * uy);
}

} // namespace

class TestPipeline : public QObject {
    Q_OBJECT
private slots:
    void wallShadowFlatAndCurved();
    void flatGroundIncidenceIsSineOfGrazing();
    void ridgeShadowsTheColumnsItsRaysCross();
    void tiltedPlaneIncidenceAndTlu();
    void farShoreEnhancement();
    void radarModeValuesFromTheRequest();
    void blurChoiceAtThresholds();
    void rayleighNoiseLaw();
    void gainLutSpotValues();
    void geoTiffPutsFeaturesOnTheGround();
    void deterministicAcrossThreads();
    void lateStageChangesReuseEarlierLayers();
    void lateStageEditsGiveTheBytesOfAFreshRun();
    void skippedStagesSaySo();
};

void TestPipeline::wallShadowFlatAndCurved()
{
    const std::string dir = tempDir("pipeline_wall");
    const double wallS = kCentre.latDeg - 300.0 / kMPerDegLat, wallN = wallS + 6.0 / kMPerDegLat;
    const double h = 20.0;
    const auto scene =
        flatScene(dir, {boxFeature(wallS, kCentre.lonDeg - 0.004, wallN, kCentre.lonDeg + 0.004, R"({"building":"yes","height":"20"})")});
    for (bool curved : {false, true}) {
        SnapshotRequest req = exactShadows(analyticRequest(kCentre, 20, 0.0, 6000, 0.65, 1024), curved);
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        const PatchGeometry& g = *s.geometry;
        int wallRow = 0, shadow = 0;
        wallAndShadow(s, 512, wallRow, shadow);
        QVERIFY(wallRow > 512);
        double x = 0, y = 0;
        g.pixelToXY(wallRow + 0.5, 512.5, x, y);
        const double Dw = y - g.radarY(), A = g.radarAltM() - kGround;
        double expectedM = 0;
        if (!curved) {
            expectedM = h * Dw / (A - h);
        } else {
            expectedM = curvedShadowEndM(kEffectiveRadius10NM, g.radarAltM(), kGround, h, Dw) - Dw;
            const double flatM = h * Dw / (A - h);
            qInfo("curvature lengthens the %.1f m wall shadow from %.1f m to %.1f m", h, flatM, expectedM);
            QVERIFY(expectedM > flatM + 5 * g.pixelSizeM());
        }
        // Shadowed pixels are those whose centres lie within the shadow beyond the wall's last
        // row: floor(L / p) of them. Slack: the shadow stage's drop is the parabola d^2 / 2Re,
        // which puts the curved shadow's end 0.10 m short of the exact circle here; 0.15 m.
        const double expectedPx = expectedM / g.pixelSizeM(), slackPx = 0.15 / g.pixelSizeM();
        QVERIFY2(shadow > expectedPx - 1 - slackPx && shadow <= expectedPx + slackPx,
                 qPrintable(
                     QString("%1 earth: shadow %2 px, expected floor(%3) px").arg(curved ? "curved" : "flat").arg(shadow).arg(expectedPx)));
    }
}

void TestPipeline::flatGroundIncidenceIsSineOfGrazing()
{
    const std::string dir = tempDir("pipeline_flat");
    const auto scene = flatScene(dir, {});
    for (bool curved : {false, true}) {
        SnapshotRequest req = exactShadows(analyticRequest(kCentre, 30, 45.0, 20000, 2.6, 256), curved);
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        const PatchGeometry& g = *s.geometry;
        QCOMPARE(cv::countNonZero(s.shadows->mask), 256 * 256);
        EarthModel earth;
        earth.curved = curved;
        double worst = 0;
        for (int r = 1; r < 255; r += 7)
            for (int c = 1; c < 255; c += 7) {
                double x = 0, y = 0;
                g.pixelToXY(r + 0.5, c + 0.5, x, y);
                const double d = std::hypot(x - g.radarX(), y - g.radarY());
                const double grazing = curved ? g.depressionDeg(d, kGround, earth) - d / g.effectiveRadiusM(earth) * kRadToDeg
                                              : std::atan2(g.radarAltM() - kGround, d) * kRadToDeg;
                worst = std::max(worst, std::abs(s.incidence->iDotN.at<float>(r, c) - std::sin(grazing * kDegToRad)));
            }
        QVERIFY2(worst < 1e-5, qPrintable(QString("worst |I.N - sin(grazing)| = %1").arg(worst)));
    }
}

void TestPipeline::ridgeShadowsTheColumnsItsRaysCross()
{
    const std::string dir = tempDir("pipeline_ridge");
    // Radar 5 nmi due south; a 300 m ridge 2 km south of the patch's near edge, from far west to
    // x_end east of the centre line. Patch 2.6 nmi, grid 256.
    const double side = 2.6 * 1852, half = side / 2, D = 5 * 1852.0;
    const double ridgeY = -half - 2000.0;
    const double xEndNear = side / 16;                        // where the ridge's end projects on the near edge
    const double xEnd = xEndNear * (D + ridgeY) / (D - half); // rays converge on the radar
    const double mPerDegLon = kMPerDegLat * std::cos(kCentre.latDeg * kDegToRad) * 1.0034; // WGS84 at 10 N
    const double ridgeLat = kCentre.latDeg + ridgeY / kMPerDegLat;
    const double endLon = kCentre.lonDeg + xEnd / mPerDegLon;
    const std::string dem = writeDemFunction(dir + "/ridge.tif", kCentre.latDeg, kCentre.lonDeg, 0.4, 0.0005, [&](double lat, double lon) {
        const bool on = std::abs(lat - ridgeLat) < 0.00075 && lon < endLon;
        return on ? kGround + 300.0 : kGround;
    });
    const auto scene = Scene::fromFiles(dem, {});
    // The report's parallel sweeps: intervening rays per column against 9 interpolated rays.
    SnapshotRequest perColumn = exactShadows(analyticRequest(kCentre, 5, 0.0, 3000, 2.6, 256), false);
    perColumn.params.shadow.sweep = SweepKind::Parallel;
    SnapshotRequest nine = perColumn;
    nine.params.shadow.rays = 9;
    SnapshotPipeline pipe(scene);
    const Snapshot a = pipe.run(perColumn);
    const Snapshot b = pipe.run(nine);
    const PatchGeometry& g = *a.geometry;
    const double blurPx = 0.0005 * mPerDegLon * (D - half) / (D + ridgeY) / g.pixelSizeM() + 2; // DEM post spacing at the edge
    for (int c = 0; c < 256; ++c) {
        const double x = g.crossRangeOfColumnM(c);
        const bool near = a.shadows->mask.at<std::uint8_t>(255, c) == 0;
        if (x < xEndNear - blurPx * g.pixelSizeM()) QVERIFY2(near, qPrintable(QString("column %1 should be shadowed").arg(c)));
        if (x > xEndNear + blurPx * g.pixelSizeM()) {
            QVERIFY2(!near, qPrintable(QString("column %1 should be lit").arg(c)));
            QCOMPARE(cv::countNonZero(a.shadows->mask.col(c)), 256);
        }
    }
    // 9 rays: rays 0..4 (x <= 0) blocked, rays 5..8 clear; the report's linear interpolation of
    // their tangents changes which near-edge pixels are hidden only between ray 4 (x = 0) and
    // ray 5 (x = side / 8). (Elsewhere the far end of the ridge's shadow may move by a pixel: the
    // interpolated tangent of two blocked rays is not the exact one.)
    int differing = 0;
    for (int c = 0; c < 256; ++c) {
        const double x = g.crossRangeOfColumnM(c);
        const bool differs = a.shadows->mask.at<std::uint8_t>(255, c) != b.shadows->mask.at<std::uint8_t>(255, c);
        differing += differs;
        if (differs)
            QVERIFY2(x > -g.pixelSizeM() && x < side / 8 + g.pixelSizeM(),
                     qPrintable(QString("column %1 (x %2 m) differs outside rays 4..5").arg(c).arg(x)));
    }
    qInfo("9 rays vs a ray per column: %d near-edge columns differ, all between rays 4 and 5", differing);
    QVERIFY2(differing >= 3, qPrintable(QString::number(differing)));
}

void TestPipeline::tiltedPlaneIncidenceAndTlu()
{
    const std::string dir = tempDir("pipeline_tilt");
    for (double slopeSign : {1.0, -1.0}) {
        // Plane rising (facing the radar, which is south) or falling to the north.
        const std::string dem = writeDemFunction(dir + "/tilt.tif", kCentre.latDeg, kCentre.lonDeg, 0.4, 0.001, [&](double lat, double) {
            return 500.0 + slopeSign * 0.2 * (lat - kCentre.latDeg) * kMPerDegLat;
        });
        const auto scene = Scene::fromFiles(dem, {});
        SnapshotRequest req = exactShadows(analyticRequest(kCentre, 10, 0.0, 25000, 1.3, 256), true);
        req.params.incidence.k1 = 0.1;
        req.params.incidence.k2 = 0.8;
        req.params.incidence.tlu = {0.0, 0.7, 1.0}; // piecewise linear: accentuates small angles
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        const PatchGeometry& g = *s.geometry;
        // The plane's slope along range as the plan view holds it.
        const cv::Mat& e = s.planView->elevation;
        const double slope = (e.at<float>(120, 128) - e.at<float>(136, 128)) / (16 * g.pixelSizeM());
        QVERIFY(std::abs(std::abs(slope) - 0.2) < 0.01);
        double x = 0, y = 0;
        g.pixelToXY(128.5, 128.5, x, y);
        const double d = std::hypot(x - g.radarX(), y - g.radarY());
        const double el = g.grazingDeg(d, e.at<float>(128, 128), EarthModel{}) * kDegToRad;
        const double expected = std::sin(el + std::atan(slope)); // tilted towards the radar adds
        const double got = s.incidence->iDotN.at<float>(128, 128);
        QVERIFY2(std::abs(got - expected) < 2e-4, qPrintable(QString("I.N %1, expected %2").arg(got).arg(expected)));
        const double v = 0.8 * got;
        const double tlu = v <= 0 ? 0 : v < 0.5 ? 1.4 * v : 0.7 + 0.6 * (std::min(v, 1.0) - 0.5);
        const double ri = s.planView->reflectivity.at<float>(128, 128);
        QVERIFY(std::abs(s.incidence->incidence.at<float>(128, 128) - ri * (0.1 + tlu)) < 1e-3);
        if (slopeSign > 0) QVERIFY(got > std::sin(el));
        else QVERIFY(got < std::sin(el));
    }
}

void TestPipeline::radarModeValuesFromTheRequest()
{
    // A request's radarModes entry for its mode gives the same bytes as the same values given as
    // params.noise; entries for other modes change nothing; the noise stage re-runs when the
    // mode's values change; bad entries are refused naming the field.
    const std::string dir = tempDir("pipeline_modes");
    const auto scene = flatScene(dir, {});
    SnapshotPipeline pipe(scene);
    SnapshotRequest base = analyticRequest(kCentre, 10, 0.0, 10000, 1.3, 128);
    base.mode = "search";
    SnapshotRequest viaParams = base;
    viaParams.params.noise.sigma = 21.5;
    viaParams.params.noise.threshold = 3;
    SnapshotRequest viaTable = base;
    viaTable.radarModes["search"] = {21.5, 3};
    viaTable.radarModes["map"] = {99, 1}; // another mode: no effect on this one
    const Snapshot a = pipe.run(base);
    const Snapshot p = pipe.run(viaParams);
    const Snapshot t = pipe.run(viaTable);
    QCOMPARE(t.sigma, 21.5);
    // Only the mode's values change (params.noise the same): the noise stage must re-run.
    SnapshotRequest viaTable2 = viaTable;
    viaTable2.radarModes["search"].sigma = 30;
    const Snapshot t2 = pipe.run(viaTable2);
    for (const auto& x : t2.timings)
        if (x.stage == "noise") QVERIFY(!x.cached);
    QCOMPARE(t2.sigma, 30.0);
    QCOMPARE(cv::countNonZero(p.image != t.image), 0);
    QVERIFY(cv::countNonZero(a.image != t.image) > 0);
    // The round trip, written only when set.
    const SnapshotRequest back = requestFromJson(requestToJson(viaTable), "q.json");
    QCOMPARE(back.radarModes.size(), std::size_t(2));
    QCOMPARE(back.radarModes.at("search").sigma, 21.5);
    QVERIFY(!requestToJson(base).contains("radarModes"));
    // Refusals.
    const RadarModeTable modes = RadarModeTable::loadDefault();
    SnapshotRequest bad = base;
    bad.radarModes["sniper"] = {5, -1};
    bad.radarModes["search"] = {-2, 300};
    const std::vector<std::string> problems = requestProblems(bad, &modes);
    auto has = [&](const std::string& s) {
        return std::any_of(problems.begin(), problems.end(), [&](const std::string& q) { return q.find(s) != std::string::npos; });
    };
    QVERIFY(has("radarModes.sniper: not a mode of the radar-mode table (known: map, noiseless, search, spotlight)"));
    QVERIFY(has("radarModes.search.sigma: -2 is not allowed"));
    QVERIFY(has("radarModes.search.threshold: 300 is not allowed"));
    try {
        requestFromJson(nlohmann::json::parse(R"({"radarModes": {"map": {"sigma": 4, "sigmma": 3}}})"), "q.json");
        QFAIL("a misspelt key was taken");
    } catch (const InputError& e) {
        QVERIFY2(std::string(e.what()).find("q.json: radarModes.map.sigmma: unknown field") != std::string::npos, e.what());
    }
}

void TestPipeline::farShoreEnhancement()
{
    const std::string dir = tempDir("pipeline_shore");
    const double h = 0.65 * 1852 / 2 / kMPerDegLat;
    for (bool waterNear : {true, false}) {
        // Water over the near (south, radar-side) half of the patch, or over the far half.
        const double s0 = waterNear ? kCentre.latDeg - 2 * h : kCentre.latDeg, n0 = waterNear ? kCentre.latDeg : kCentre.latDeg + 2 * h;
        const auto scene = flatScene(dir, {boxFeature(s0, kCentre.lonDeg - 0.02, n0, kCentre.lonDeg + 0.02, R"({"natural":"water"})")});
        for (int shift : {1, 4}) {
            SnapshotRequest req = exactShadows(analyticRequest(kCentre, 10, 0.0, 25000, 0.65, 256), true);
            req.params.farShore.pixels = 3;
            req.params.farShore.shift = shift;
            SnapshotPipeline pipe(scene);
            const Snapshot s = pipe.run(req);
            const cv::Mat& water = s.planView->water;
            const cv::Mat& shore = s.incidence->shoreMask;
            if (!waterNear) {
                QCOMPARE(cv::countNonZero(shore), 0); // land to water: nothing
                continue;
            }
            for (int c = 0; c < 256; c += 5) {
                int t = -1; // first land row beyond the water (far side of the shore)
                for (int r = 255; r > 0; --r)
                    if (water.at<std::uint8_t>(r, c) && !water.at<std::uint8_t>(r - 1, c)) {
                        t = r - 1;
                        break;
                    }
                QVERIFY(t > 100 && t < 156);
                for (int r = 0; r < 256; ++r) {
                    const bool expected = r <= t && r > t - 3;
                    QVERIFY2((shore.at<std::uint8_t>(r, c) != 0) == expected, qPrintable(QString("row %1 col %2").arg(r).arg(c)));
                    const float inc = s.incidence->incidence.at<float>(r, c), img = s.incidence->image.at<float>(r, c);
                    const float sh = s.shadows->smoothed.at<float>(r, c);
                    const float want = expected ? std::min(255.0f, inc * (1 << shift)) * sh : inc * sh;
                    QVERIFY(std::abs(img - want) < 1e-3);
                }
            }
            if (shift == 4) {
                double mx = 0;
                cv::minMaxLoc(s.incidence->image, nullptr, &mx);
                QCOMPARE(mx, 255.0); // clipped
            }
        }
    }
}

void TestPipeline::blurChoiceAtThresholds()
{
    const BlurParams p;
    QCOMPARE(chooseBlur(14.9, p), BlurChoice::Large);
    QCOMPARE(chooseBlur(15.0, p), BlurChoice::Small);
    QCOMPARE(chooseBlur(60.0, p), BlurChoice::Small);
    QCOMPARE(chooseBlur(60.1, p), BlurChoice::None);
    QCOMPARE(chooseBlur(0.0, p), BlurChoice::Large);
    // The 1 x 4 kernel blurs along the row (azimuth) only.
    cv::Mat img(8, 8, CV_32F, cv::Scalar(0));
    img.at<float>(4, 4) = 100;
    const cv::Mat out = applyBlur(img, BlurChoice::Small, p);
    QCOMPARE(cv::countNonZero(out.row(3)), 0);
    QCOMPARE(cv::countNonZero(out.row(4)), 4);
    QVERIFY(std::abs(cv::sum(out)[0] - 100) < 1e-3);
    BlurParams zero = p;
    zero.smallKernel.assign(4, 0.0);
    QVERIFY_THROWS_EXCEPTION(InputError, applyBlur(img, BlurChoice::Small, zero));
}

void TestPipeline::rayleighNoiseLaw()
{
    const double sigma = 10.0;
    cv::Mat img(256, 256, CV_32F, cv::Scalar(100.0f));
    img(cv::Rect(0, 0, 256, 16)).setTo(10.0f); // below the threshold: shadow, water, roads
    const cv::Mat out = applyNoise(img, 42, sigma, 16.0);
    QCOMPARE(cv::countNonZero(out(cv::Rect(0, 0, 256, 16)) != 10.0f), 0);
    std::vector<double> v;
    for (int r = 16; r < 256; ++r)
        for (int c = 0; c < 256; ++c) v.push_back(out.at<float>(r, c) - 100.0);
    std::sort(v.begin(), v.end());
    double dmax = 0;
    const double n = static_cast<double>(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double F = 1 - std::exp(-v[i] * v[i] / (2 * sigma * sigma));
        dmax = std::max({dmax, std::abs(F - i / n), std::abs(F - (i + 1) / n)});
    }
    const double critical = 1.95 / std::sqrt(n); // Kolmogorov-Smirnov, alpha = 0.001
    qInfo("KS statistic %.5f (critical %.5f at alpha 0.001, n = %.0f)", dmax, critical, n);
    QVERIFY2(dmax < critical, qPrintable(QString::number(dmax)));
    double mean = 0, var = 0;
    for (double x : v) mean += x / n;
    for (double x : v) var += (x - mean) * (x - mean) / n;
    QVERIFY(std::abs(std::sqrt(var) - 0.655 * sigma) < 0.05); // the table's statement
}

void TestPipeline::gainLutSpotValues()
{
    // out = clip(round(slope (in - intercept)), 0, 255), worked by hand (halves round away from 0).
    struct Spot {
        double slope, intercept;
        int in, out;
    };
    const Spot spots[] = {
        {1.0, 0.0, 0, 0},      {1.0, 0.0, 128, 128},   {1.0, 0.0, 255, 255}, // identity
        {0.5, -20.0, 0, 10},   {0.5, -20.0, 1, 11},    {0.5, -20.0, 3, 12},  // 10.5 -> 11, 11.5 -> 12
        {0.5, -20.0, 100, 60}, {0.5, -20.0, 255, 138},                       // 137.5 -> 138
        {1.0, 40.0, 0, 0},     {1.0, 40.0, 39, 0},     {1.0, 40.0, 40, 0},     {1.0, 40.0, 41, 1},
        {1.0, 40.0, 255, 215}, {2.5, 40.0, 41, 3},     {2.5, 40.0, 42, 5},     {2.5, 40.0, 100, 150}, // 2.5 -> 3
        {2.5, 40.0, 141, 253}, {2.5, 40.0, 142, 255},  {2.5, 40.0, 143, 255},                         // 252.5 -> 253; 257.5 clipped
        {2.0, -20.0, 0, 40},   {2.0, -20.0, 107, 254}, {2.0, -20.0, 108, 255}, {2.0, -20.0, 200, 255},
        {2.5, 300.0, 255, 0},  {0.5, 300.0, 255, 0},   {2.5, 300.0, 0, 0}, // intercept beyond the input range
    };
    for (const Spot& p : spots) {
        const auto lut = gainLut(p.slope, p.intercept);
        QVERIFY2(lut[p.in] == p.out, qPrintable(QString("slope %1 intercept %2: LUT[%3] = %4, expected %5")
                                                    .arg(p.slope)
                                                    .arg(p.intercept)
                                                    .arg(p.in)
                                                    .arg(lut[p.in])
                                                    .arg(p.out)));
    }
    const auto identity = gainLut(1.0, 0.0);
    for (int i = 0; i < 256; ++i) QCOMPARE(static_cast<int>(identity[i]), i);
    cv::Mat img(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i) img.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    const cv::Mat out = applyGain(img, 2.0, 50);
    QCOMPARE(static_cast<int>(out.at<std::uint8_t>(0, 100)), 100);
    QCOMPARE(static_cast<int>(out.at<std::uint8_t>(0, 40)), 0);
    QCOMPARE(static_cast<int>(out.at<std::uint8_t>(0, 250)), 255);
}

void TestPipeline::geoTiffPutsFeaturesOnTheGround()
{
    const std::string dir = tempDir("pipeline_geotiff");
    const double s0 = kCentre.latDeg + 0.001, w0 = kCentre.lonDeg - 0.002;
    const auto scene = flatScene(dir, {boxFeature(s0, w0, s0 + 0.002, w0 + 0.002, R"({"building":"yes","height":"30"})")});
    SnapshotRequest req = exactShadows(analyticRequest(kCentre, 15, 33.0, 20000, 1.3, 512), true);
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(req);
    writeSnapshot(s, dir + "/snap", true);
    GDALAllRegister();
    GDALDatasetUniquePtr ds(GDALDataset::Open((dir + "/snap_height.tif").c_str(), GDAL_OF_RASTER));
    QVERIFY(ds);
    double gt[6], inv[6];
    ds->GetGeoTransform(gt);
    QVERIFY(GDALInvGeoTransform(gt, inv));
    OGRSpatialReference wgs84, tif(*ds->GetSpatialRef());
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    tif.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation> ct(OGRCreateCoordinateTransformation(&wgs84, &tif));
    // The building's four corners through PROJ and the file's geotransform, against our geometry.
    const LatLon corners[4] = {{s0, w0}, {s0, w0 + 0.002}, {s0 + 0.002, w0 + 0.002}, {s0 + 0.002, w0}};
    std::vector<float> h(512 * 512);
    QCOMPARE(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, 512, 512, h.data(), 512, 512, GDT_Float32, 0, 0), CE_None);
    double cx = 0, cy = 0;
    for (const LatLon& p : corners) {
        double x = p.lonDeg, y = p.latDeg;
        QVERIFY(ct->Transform(1, &x, &y));
        const double px = inv[0] + inv[1] * x + inv[2] * y, py = inv[3] + inv[4] * x + inv[5] * y;
        double row = 0, col = 0;
        s.geometry->latLonToPixel(p, row, col);
        QVERIFY2(std::abs(px - col) < 0.5 && std::abs(py - row) < 0.5,
                 qPrintable(QString("GeoTIFF (%1, %2) vs geometry (%3, %4)").arg(px).arg(py).arg(col).arg(row)));
        cx += px / 4;
        cy += py / 4;
    }
    // The building really is at those pixels: inside near each corner, outside beyond it.
    for (const LatLon& p : corners) {
        double x = p.lonDeg, y = p.latDeg;
        ct->Transform(1, &x, &y);
        const double px = inv[0] + inv[1] * x + inv[2] * y, py = inv[3] + inv[4] * x + inv[5] * y;
        const double ux = (cx - px) / std::hypot(cx - px, cy - py), uy = (cy - py) / std::hypot(cx - px, cy - py);
        auto at = [&](double fx, double fy) { return h[static_cast<int>(fy) * 512 + static_cast<int>(fx)]; };
        QVERIFY(at(px + 3 * ux, py + 3 * uy) > 0);
        QCOMPARE(at(px - 3 * ux, py - 3 * uy), 0.0f);
    }
}

void TestPipeline::deterministicAcrossThreads()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req;
    req.patch.center = scene->defaults().patchCenter;
    req.patch.ownship = scene->defaults().ownship;
    req.patch.grid = 512;
    req.seed = 7;
    const int many = openCvLoopThreads(2);
    if (many == 1)
        QSKIP("OPENCV_FOR_THREADS_NUM=1 keeps OpenCV's loops on one thread (the ThreadSanitizer run: TBB is not "
              "instrumented); one thread against two is the normal and ASan builds' to compare");
    std::vector<cv::Mat> layers[2];
    const int threads = cv::getNumThreads();
    for (int i : {0, 1}) {
        cv::setNumThreads(i == 0 ? 1 : many);
        SnapshotPipeline pipe(scene);
        const Snapshot s = pipe.run(req);
        layers[i] = {s.image, s.noisy, s.prenoise, s.planView->elevation, s.planView->reflectivity, s.shadows->mask, s.incidence->iDotN};
    }
    // Back to the count the test found (not OpenCV's default: under TSan the later functions
    // must stay on one thread too).
    cv::setNumThreads(threads);
    for (std::size_t i = 0; i < layers[0].size(); ++i) {
        const cv::Mat& a = layers[0][i];
        const cv::Mat& b = layers[1][i];
        QVERIFY(a.size() == b.size() && a.type() == b.type());
        QVERIFY2(std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0, qPrintable(QString("layer %1 differs").arg(i)));
    }
}

void TestPipeline::lateStageChangesReuseEarlierLayers()
{
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req;
    req.patch.center = scene->defaults().patchCenter;
    req.patch.ownship = scene->defaults().ownship;
    SnapshotPipeline pipe(scene);
    const Snapshot a = pipe.run(req);
    req.params.noise.sigma = 25;
    const Snapshot b = pipe.run(req);
    for (const auto& t : b.timings) QVERIFY2(t.stage == "noise" ? !t.cached : t.cached, qPrintable(QString::fromStdString(t.stage)));
    QVERIFY(a.shadows.get() == b.shadows.get());
    req.params.farShore.pixels = 5;
    const Snapshot c = pipe.run(req);
    for (const auto& t : c.timings) {
        const bool early = t.stage == "geometry" || t.stage == "planView" || t.stage == "shadows" || t.stage == "intrapatchSweep";
        QVERIFY2(early ? t.cached : !t.cached, qPrintable(QString::fromStdString(t.stage)));
    }
    req.params.gain = {2.0, 30.0}; // display only: nothing re-runs
    const Snapshot d = pipe.run(req);
    for (const auto& t : d.timings) QVERIFY(t.cached);
}

void TestPipeline::lateStageEditsGiveTheBytesOfAFreshRun()
{
    // The workbench's edits on one pipeline (the stage cache: the far-shore and brightening
    // masks, Ro, the noise field kept while other inputs change; 2 threads) against a fresh
    // pipeline on one thread for the same request: every late layer byte for byte.
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req;
    req.patch.center = scene->defaults().patchCenter;
    req.patch.ownship = scene->defaults().ownship;
    req.patch.scaleNmi = scene->defaults().scaleNmi; // the scene's own patch, with its lake
    req.patch.grid = 384;                            // not a multiple of the mask bands (128) nor of the vector widths
    req.seed = 11;
    std::vector<std::pair<const char*, std::function<void(SnapshotRequest&)>>> edits = {
        {"base", [](SnapshotRequest&) {}},
        {"farShore.pixels", [](SnapshotRequest& r) { r.params.farShore.pixels += 3; }},
        {"farShore.shift", [](SnapshotRequest& r) { r.params.farShore.shift = 2; }},
        {"farShore.waterThreshold",
         [](SnapshotRequest& r) { r.params.farShore.waterThreshold = 60; }}, // dark land as water: transitions on the default scene
        {"brightening.stepM", [](SnapshotRequest& r) { r.params.brightening.stepM = 1.5; }},
        {"brightening.pixels", [](SnapshotRequest& r) { r.params.brightening.pixels += 2; }},
        {"incidence.tlu", [](SnapshotRequest& r) { r.params.incidence.tlu[3] *= 0.5; }},
        {"incidence.k1", [](SnapshotRequest& r) { r.params.incidence.k1 += 0.1; }},
        {"incidence.k2", [](SnapshotRequest& r) { r.params.incidence.k2 *= 0.9; }},
        {"blur small",
         [](SnapshotRequest& r) {
             r.params.blur.noneAboveDeg = 90;
             r.params.blur.narrowBelowDeg = 0;
         }},
        {"blur large", [](SnapshotRequest& r) { r.params.blur.narrowBelowDeg = 90; }},
        {"blur 9 x 15",
         [](SnapshotRequest& r) {
             r.params.blur.largeRows = 9;
             r.params.blur.largeCols = 15;
             r.params.blur.largeKernel.assign(135, 0.0);
             for (int i = 0; i < 135; ++i) r.params.blur.largeKernel[static_cast<std::size_t>(i)] = 1.0 + (i * 7919 % 13);
         }},
        {"noise.sigma", [](SnapshotRequest& r) { r.params.noise.sigma = 17; }},
        {"noise.threshold", [](SnapshotRequest& r) { r.params.noise.threshold = 40; }},
        {"seed", [](SnapshotRequest& r) { r.seed = 12; }},
        {"sigma 0", [](SnapshotRequest& r) { r.params.noise.sigma = 0; }},
        {"sigma back", [](SnapshotRequest& r) { r.params.noise.sigma = 9; }},
    };
    SnapshotPipeline cached(scene);
    int shorePixels = 0, brightPixels = 0;
    const int threads = cv::getNumThreads();
    for (const auto& [name, edit] : edits) {
        edit(req);
        cv::setNumThreads(openCvLoopThreads(2)); // 1 in the ThreadSanitizer run (TestSupport.h)
        const Snapshot a = cached.run(req);
        cv::setNumThreads(1);
        SnapshotPipeline fresh(scene);
        const Snapshot b = fresh.run(req);
        cv::setNumThreads(threads);
        const std::vector<std::pair<const char*, std::pair<cv::Mat, cv::Mat>>> layers = {
            {"image", {a.image, b.image}},
            {"noisy", {a.noisy, b.noisy}},
            {"prenoise", {a.prenoise, b.prenoise}},
            {"incidence image", {a.incidence->image, b.incidence->image}},
            {"Ro", {a.incidence->incidence, b.incidence->incidence}},
            {"shore mask", {a.incidence->shoreMask, b.incidence->shoreMask}},
            {"bright mask", {a.incidence->brightMask, b.incidence->brightMask}},
        };
        for (const auto& [layer, m] : layers) {
            const QString what = QString("%1 after the edit %2").arg(layer, name);
            QVERIFY2(m.first.size() == m.second.size() && m.first.type() == m.second.type(), qPrintable(what));
            QVERIFY2(std::memcmp(m.first.data, m.second.data, m.first.total() * m.first.elemSize()) == 0, qPrintable(what + " differs"));
        }
        shorePixels = std::max(shorePixels, cv::countNonZero(a.incidence->shoreMask));
        brightPixels = std::max(brightPixels, cv::countNonZero(a.incidence->brightMask));
    }
    // The masks were not empty (else their edits would prove nothing here).
    QVERIFY(shorePixels > 0);
    QVERIFY(brightPixels > 0);
}

void TestPipeline::skippedStagesSaySo()
{
    const std::string dir = tempDir("pipeline_skip");
    const auto scene = flatScene(dir, {});
    SnapshotPipeline pipe(scene);
    const Snapshot s = pipe.run(analyticRequest(kCentre, 10, 0.0, 10000, 1.3, 128));
    std::map<std::string, StageTiming> t;
    for (const auto& x : s.timings) t[x.stage] = x;
    QVERIFY(t["farShore"].skipped && QString::fromStdString(t["farShore"].note).contains("no water"));
    QVERIFY(t["brightening"].skipped && QString::fromStdString(t["brightening"].note).contains("no 3-D features"));
    QVERIFY(QString::fromStdString(t["shadows"].note).contains("intervening terrain casts no shadow"));
    QVERIFY(t["blur"].skipped); // broadside
    // Flat ground seen from 10,000 ft: nothing in the patch can shade the patch.
    QVERIFY(t["intrapatchSweep"].skipped && QString::fromStdString(t["intrapatchSweep"].note).contains("back-facing slope"));
    QCOMPARE(s.shadows->intrapatchSamples, 0L);
    QCOMPARE(s.shadows->shadowedPixels, 0);
    // No water flag, but the reflectivity test at 255 takes every pixel as water: the far-shore
    // stage must run (skipping it on the flag alone would drop enhancements), unless the
    // request takes water from the flag only.
    SnapshotRequest dark = analyticRequest(kCentre, 10, 0.0, 10000, 1.3, 128);
    dark.params.farShore.waterThreshold = 255;
    auto farShoreOf = [&](const SnapshotRequest& r) {
        for (const auto& x : pipe.run(r).timings)
            if (x.stage == "farShore") return x;
        return StageTiming{};
    };
    QVERIFY(!farShoreOf(dark).skipped);
    dark.params.farShore.waterSource = WaterSource::Flag;
    const StageTiming flagOnly = farShoreOf(dark);
    QVERIFY(flagOnly.skipped && QString::fromStdString(flagOnly.note).contains("water source: flag"));
    dark.params.farShore.enabled = false;
    QCOMPARE(QString::fromStdString(farShoreOf(dark).note), QString("switched off"));
}

QTEST_GUILESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
