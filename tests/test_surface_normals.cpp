// A terrain surface without facets: the plan view's terrain gradient (normals at the
// DEM posts, interpolated) against analytic surfaces sampled at the posts, the jump of I.N across
// post lines against its change inside a post cell, and exact planes. The oracle is the analytic
// function composed with the patch geometry's own pixel -> WGS84 mapping, differentiated
// numerically at a hundredth of a pixel.
#include "base/Units.h"
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "PipelineFixtures.h"
#include "sar/Incidence.h"
#include "TestSupport.h"

#include <opencv2/core.hpp>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace sarsnap::core;
using namespace sarsnap::test;

namespace {

const LatLon kCentre{10.0, 20.0};
constexpr double kMPerDegLat = 110608.0, kMPerDegLon = 109640.0; // at 10 N (any constants do: the oracle uses the same)
constexpr double kPostDeg = 0.0008;                              // about 88 m posts, as 3" DTED
constexpr int kGrid = 512;                                       // 1.3 nmi: 4.7 m pixels, about 19 per post

using Surface = std::function<double(double eastM, double northM)>;

double eastOf(double lonDeg) { return (lonDeg - kCentre.lonDeg) * kMPerDegLon; }
double northOf(double latDeg) { return (latDeg - kCentre.latDeg) * kMPerDegLat; }

struct Setup {
    std::shared_ptr<Scene> scene;
    SnapshotRequest req;
    Surface f;
};

Setup make(const std::string& name, const Surface& f, double postDeg = kPostDeg)
{
    const std::string dir = tempDir("surface_normals_" + name);
    const std::string dem = writeDemFunction(dir + "/dem.tif", kCentre.latDeg, kCentre.lonDeg, 0.12, postDeg,
                                             [&](double lat, double lon) { return f(eastOf(lon), northOf(lat)); });
    // Seen from 8 nmi south-west at 25,000 ft: the patch is turned against the
    // DEM's grid, so post lines cross the pixel rows obliquely.
    return {Scene::fromFiles(dem, {}), analyticRequest(kCentre, 8.0, 45.0, 25000.0, 1.3, kGrid), f};
}

/// The analytic gradient in the patch frame (rise per metre towards increasing columns and
/// towards decreasing rows) at every pixel centre.
cv::Mat analyticSlope(const PatchGeometry& g, const Surface& f)
{
    const int n = g.grid();
    const double d = 0.01, pix = g.pixelSizeM();
    auto z = [&](double row, double col) {
        const LatLon p = g.pixelToLatLon(row, col);
        return f(eastOf(p.lonDeg), northOf(p.latDeg));
    };
    cv::Mat out(n, n, CV_32FC2);
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r)
            for (int c = 0; c < n; ++c) {
                const double rr = r + 0.5, cc = c + 0.5;
                out.at<cv::Vec2f>(r, c) = {static_cast<float>((z(rr, cc + d) - z(rr, cc - d)) / (2 * d * pix)),
                                           static_cast<float>((z(rr - d, cc) - z(rr + d, cc)) / (2 * d * pix))};
            }
    });
    return out;
}

/// Angle in degrees between the normals of two gradients.
double normalAngleDeg(double ax, double ay, double bx, double by)
{
    const double dot = (ax * bx + ay * by + 1) / std::sqrt((ax * ax + ay * ay + 1) * (bx * bx + by * by + 1));
    return std::acos(std::min(1.0, dot)) * kRadToDeg;
}

struct NormalError {
    double maxDeg = 0, rmsDeg = 0;
};

/// The plan view's gradient (terrainSlope, or Horn on its bilinear elevation where it has none)
/// against the analytic one, two pixels in from the edges.
NormalError normalError(const PatchGeometry& g, const PlanView& pv, const cv::Mat& truth)
{
    const int n = g.grid();
    const double inv8 = 1.0 / (8 * g.pixelSizeM());
    NormalError e;
    double sum2 = 0;
    long count = 0;
    for (int r = 2; r < n - 2; ++r)
        for (int c = 2; c < n - 2; ++c) {
            double gx = 0, gy = 0;
            if (!pv.terrainSlope.empty()) {
                gx = pv.terrainSlope.at<cv::Vec2f>(r, c)[0];
                gy = pv.terrainSlope.at<cv::Vec2f>(r, c)[1];
            } else {
                auto z = [&](int rr, int cc) { return static_cast<double>(pv.elevation.at<float>(rr, cc)); };
                gx = ((z(r - 1, c + 1) + 2 * z(r, c + 1) + z(r + 1, c + 1)) - (z(r - 1, c - 1) + 2 * z(r, c - 1) + z(r + 1, c - 1))) * inv8;
                gy = ((z(r - 1, c - 1) + 2 * z(r - 1, c) + z(r - 1, c + 1)) - (z(r + 1, c - 1) + 2 * z(r + 1, c) + z(r + 1, c + 1))) * inv8;
            }
            const cv::Vec2f t = truth.at<cv::Vec2f>(r, c);
            const double a = normalAngleDeg(gx, gy, t[0], t[1]);
            e.maxDeg = std::max(e.maxDeg, a);
            sum2 += a * a;
            ++count;
        }
    e.rmsDeg = std::sqrt(sum2 / count);
    return e;
}

struct Jumps {
    double acrossMax = 0, withinMax = 0; ///< largest |delta I.N| between neighbouring pixels
    double ratio() const { return withinMax > 0 ? acrossMax / withinMax : 0; }
};

/// |I.N difference| between horizontally and vertically neighbouring pixels, split into pairs
/// whose two pixel centres lie in different DEM post cells (the pair straddles a post line) and
/// pairs inside a cell (every pixel of the pair's 3 x 4 neighbourhood, which Horn's stencils
/// reach, in the same cell).
Jumps jumps(const PatchGeometry& g, const Dem& dem, const cv::Mat& dot)
{
    const int n = g.grid();
    cv::Mat cellId(n, n, CV_64F);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) {
            double col = 0, row = 0;
            dem.toPost(g.pixelToLatLon(r + 0.5, c + 0.5), col, row);
            cellId.at<double>(r, c) = std::floor(col) * 100000 + std::floor(row);
        }
    Jumps j;
    for (int r = 2; r < n - 3; ++r)
        for (int c = 2; c < n - 3; ++c)
            for (const auto& [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
                const double d = std::abs(dot.at<float>(r, c) - dot.at<float>(r + dr, c + dc));
                const double id = cellId.at<double>(r, c);
                if (id != cellId.at<double>(r + dr, c + dc)) {
                    j.acrossMax = std::max(j.acrossMax, d);
                    continue;
                }
                bool inside = true;
                for (int rr = r - 1; rr <= r + dr + 1 && inside; ++rr)
                    for (int cc = c - 1; cc <= c + dc + 1 && inside; ++cc) inside = cellId.at<double>(rr, cc) == id;
                if (inside) j.withinMax = std::max(j.withinMax, d);
            }
    return j;
}

struct Run {
    PatchGeometry g;
    PlanView pv;
};

Run run(const Setup& s, bool smooth)
{
    PlanViewParams p;
    p.texture = false;
    p.smoothNormals = smooth;
    PatchGeometry g(s.req.patch);
    return {g, buildPlanView(*s.scene, g, p)};
}

Surface gaussianHill()
{
    return [](double e, double n) { return 500.0 + 300.0 * std::exp(-(e * e + n * n) / (2 * 600.0 * 600.0)); };
}

Surface tiltedSinusoid()
{
    // A plane rising 10 % east and 5 % north with ridges 40 m high every 800 m (9 posts) at 30
    // degrees from east.
    return [](double e, double n) {
        return 500.0 + 0.1 * e + 0.05 * n + 40.0 * std::sin(2 * M_PI * (e * std::cos(M_PI / 6) + n * std::sin(M_PI / 6)) / 800.0);
    };
}

} // namespace

class TestSurfaceNormals : public QObject {
    Q_OBJECT
private slots:
    void smoothSurfaces_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<double>("maxDegBound");
        QTest::addColumn<double>("rmsDegBound");
        // Bounds: measured errors (Gaussian hill max 0.28, RMS 0.13 degrees; sinusoid max 1.84,
        // RMS 1.05 degrees: its ridges are only 9 posts apart, where central differences lose
        // 8 % of the slope) with a margin; Horn on the bilinear pixels misses by 1.6 to 8 times
        // more (printed).
        QTest::newRow("gaussian hill (300 m, sigma 600 m)") << 0 << 0.4 << 0.18;
        QTest::newRow("tilted sinusoid (40 m, 800 m)") << 1 << 2.2 << 1.2;
    }
    void smoothSurfaces()
    {
        QFETCH(int, which);
        QFETCH(double, maxDegBound);
        QFETCH(double, rmsDegBound);
        const Setup s = make(which == 0 ? "hill" : "sinusoid", which == 0 ? gaussianHill() : tiltedSinusoid());
        const Run smooth = run(s, true), faceted = run(s, false);
        QVERIFY2(!smooth.pv.terrainSlope.empty(), "pixels are finer than posts: the plan view must carry the terrain's slope");
        QVERIFY(faceted.pv.terrainSlope.empty());
        const cv::Mat truth = analyticSlope(smooth.g, s.f);
        const NormalError e = normalError(smooth.g, smooth.pv, truth), old = normalError(faceted.g, faceted.pv, truth);
        qInfo("normal error against the analytic surface: smooth max %.3f RMS %.3f deg; faceted (Horn on bilinear) max %.3f RMS %.3f deg",
              e.maxDeg, e.rmsDeg, old.maxDeg, old.rmsDeg);
        QVERIFY2(e.maxDeg < maxDegBound, qPrintable(QString("max normal error %1 deg, bound %2").arg(e.maxDeg).arg(maxDegBound)));
        QVERIFY2(e.rmsDeg < rmsDegBound, qPrintable(QString("RMS normal error %1 deg, bound %2").arg(e.rmsDeg).arg(rmsDegBound)));
        QVERIFY2(e.rmsDeg < old.rmsDeg, "the smooth normals must be closer to the analytic surface than the facets");

        // The jump of I.N across post lines against its change inside a cell, per-pixel radar
        // direction on the 4/3 earth, as the pipeline runs it.
        const Dem& dem = *s.scene->dems().front();
        const IncidenceParams ip;
        const EarthModel earth;
        const Jumps js = jumps(smooth.g, dem, incidenceDot(smooth.g, smooth.pv, ip, earth));
        const Jumps jf = jumps(faceted.g, dem, incidenceDot(faceted.g, faceted.pv, ip, earth));
        qInfo("largest |delta I.N| between neighbouring pixels: smooth across post lines %.5f, within cells %.5f (ratio %.2f); "
              "faceted %.5f, %.5f (ratio %.2f)",
              js.acrossMax, js.withinMax, js.ratio(), jf.acrossMax, jf.withinMax, jf.ratio());
        // Within a cell the interpolated gradient changes linearly; across a line it changes at
        // the mean of the two cells' rates, so no larger (5 % for float rounding).
        QVERIFY2(js.acrossMax <= 1.05 * js.withinMax,
                 qPrintable(QString("I.N jumps %1 across post lines, at most %2 within cells").arg(js.acrossMax).arg(js.withinMax)));
        // The test sees facets where there are facets.
        QVERIFY2(jf.ratio() > 2, qPrintable(QString("faceted surface: jump ratio %1, expected facets").arg(jf.ratio())));
    }

    void planesExact_data()
    {
        QTest::addColumn<double>("east");
        QTest::addColumn<double>("north");
        QTest::newRow("flat") << 0.0 << 0.0;
        QTest::newRow("tilted 20 % east, 10 % north") << 0.2 << 0.1;
        QTest::newRow("tilted 35 % south-west") << -0.25 << -0.25;
    }
    void planesExact()
    {
        QFETCH(double, east);
        QFETCH(double, north);
        const Surface plane = [=](double e, double n) { return 3000.0 + east * e + north * n; };
        const Setup s = make("plane", plane);
        const Run smooth = run(s, true);
        QVERIFY(!smooth.pv.terrainSlope.empty());
        const cv::Mat truth = analyticSlope(smooth.g, plane);
        const NormalError e = normalError(smooth.g, smooth.pv, truth);
        qInfo("plane: max normal error %.2e deg", e.maxDeg);
        // Exact up to Float32 posts (a quarter of a millimetre at 3 km) and float gradients.
        QVERIFY2(e.maxDeg < 1e-3, qPrintable(QString("plane normal error %1 deg").arg(e.maxDeg)));
        // And incidence uses it: I.N from the plan view equals I.N from the analytic gradient.
        PlanView exact = smooth.pv;
        exact.terrainSlope = truth;
        const cv::Mat a = incidenceDot(smooth.g, smooth.pv, IncidenceParams{}, EarthModel{});
        const cv::Mat b = incidenceDot(smooth.g, exact, IncidenceParams{}, EarthModel{});
        QVERIFY(cv::norm(a, b, cv::NORM_INF) < 1e-5);
    }

    void coarsePixelsKeepHorn()
    {
        // Pixels coarser than posts (64 pixels over 1.3 nmi, 38 m, on 22 m posts) carry no slope:
        // Horn on the pixels already averages over the posts.
        const Setup s = make("coarse", gaussianHill(), kPostDeg / 4);
        SnapshotRequest req = s.req;
        req.patch.grid = 64;
        PatchGeometry g(req.patch);
        PlanViewParams p;
        p.texture = false;
        QVERIFY(buildPlanView(*s.scene, g, p).terrainSlope.empty());
    }
};

QTEST_GUILESS_MAIN(TestSurfaceNormals)
#include "test_surface_normals.moc"
