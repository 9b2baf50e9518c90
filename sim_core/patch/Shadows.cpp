#include "patch/Shadows.h"

#include "base/CpuDispatch.h"
#include "base/Error.h"
#include "base/Kernel.h"
#include "base/Knots.h"
#include "base/ReleaseOnUnwind.h"
#include "patch/OuterFeatures.h"
#include "patch/PatchSampling.h"
#include "patch/RadialShadows.h"
#include "patch/RayFanLattice.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sarsnap::core {

namespace {

/// a + b (CV_32F, one size) in bands of rows on every thread: cv::add takes one.
cv::Mat sumOf(const cv::Mat& a, const cv::Mat& b)
{
    cv::Mat out(a.size(), CV_32F);
    cv::parallel_for_(cv::Range(0, a.rows), [&](const cv::Range& rr) SARSNAP_VECTOR_CLONES {
        for (int r = rr.start; r < rr.end; ++r) {
            const float* __restrict x = a.ptr<float>(r);
            const float* __restrict y = b.ptr<float>(r);
            float* __restrict o = out.ptr<float>(r);
            for (int c = 0; c < a.cols; ++c) o[c] = x[c] + y[c];
        }
    });
    return out;
}

/// The report's intrapatch sweep: one front-to-back pass per column, starting from the
/// column's interpolated intervening tangent.
void parallelSweep(const PatchGeometry& g, const cv::Mat& surface, const ShadowParams& p, ShadowResult& res)
{
    const int N = g.grid();
    const double altM = g.radarAltM();
    const double twoRe = g.twoEffectiveRadiusM(earthModelOf(p));
    res.mask.create(N, N, CV_8U);
    std::vector<int> byIntervening(N, 0);
    // With the radar over the patch the columns are swept outward from its row, both ways, and
    // nothing intervenes; otherwise front to back from the near edge.
    double rx = 0, ry = 0;
    g.xyToPixel(g.radarX(), g.radarY(), ry, rx);
    const bool over = ry > 0 && ry < N;
    const int split = over ? std::clamp(static_cast<int>(std::floor(ry)), 0, N - 1) : N - 1;
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& cols) {
        for (int c = cols.start; c < cols.end; ++c) {
            const double x = g.crossRangeOfColumnM(c);
            const double startTan = over ? 1e300 : res.intervening.columnTangents[c];
            auto sweep = [&](int from, int to, int dir) {
                double tanMin = startTan;
                for (int r = from; r != to; r += dir) {
                    double xx = 0, y = 0;
                    g.pixelToXY(r + 0.5, c + 0.5, xx, y);
                    // The report's Dp is the range-only distance; the true distance adds cross-range.
                    const double dy = std::abs(y - g.radarY());
                    const double d = p.reportDistance ? dy : std::hypot(x - g.radarX(), dy);
                    if (d <= 1e-6) {
                        res.mask.at<std::uint8_t>(r, c) = 1;
                        continue;
                    } // under the radar
                    const double t = depressionTangent(altM, surface.at<float>(r, c), d, twoRe);
                    if (t > tanMin) {
                        res.mask.at<std::uint8_t>(r, c) = 0;
                        if (t > startTan) ++byIntervening[c]; // hidden by the intervening horizon alone
                    } else {
                        tanMin = t;
                        res.mask.at<std::uint8_t>(r, c) = 1;
                    }
                }
            };
            sweep(split, -1, -1);              // towards far range
            if (over) sweep(split + 1, N, +1); // towards near range, behind the radar
        }
    });
    for (int c = 0; c < N; ++c) res.shadowedByIntervening += byIntervening[c];
}

/// Ray samples per chunk: between the early-stop checks, and one vectorised pass each.
constexpr int kChunk = 128;

/// The least depression tangent of samples k0 + 1 .. k0 + m (el[k] at (k0 + k + 1) step, m <= kChunk):
/// the tangents in one loop and their least in eight lanes, both of which GCC vectorises (a running
/// std::min over doubles it does not: NaN and signed zero make the order matter to it; here there
/// is no NaN, and the least value is the same in any order).
SARSNAP_VECTOR_CLONES [[gnu::noinline]] double lowestDepressionTangent(const ElevationSample* __restrict el, int m, int k0, double step,
                                                                       double altM, double twoRe)
{
    double tan[kChunk];
    for (int k = 0; k < m; ++k) tan[k] = depressionTangent(altM, el[k].elevationM, (k0 + k + 1) * step, twoRe);
    constexpr int kLanes = 8;
    double lane[kLanes];
    for (double& l : lane) l = 1e300;
    int k = 0;
    for (; k + kLanes <= m; k += kLanes)
        for (int j = 0; j < kLanes; ++j) lane[j] = tan[k + j] < lane[j] ? tan[k + j] : lane[j];
    double least = 1e300;
    for (double l : lane) least = std::min(least, l);
    for (; k < m; ++k) least = std::min(least, tan[k]);
    return least;
}

} // namespace

RayTerrain::RayTerrain(const Scene& scene, const PatchGeometry& g, double altM, double twoRe)
    : scene_(scene), g_(g), altM_(altM), twoRe_(twoRe)
{
    if (scene.dems().size() == 1) dem_ = scene.dems().front().get();
    hmax_ = -1e300;
    for (const auto& d : scene.dems()) hmax_ = std::max(hmax_, d->maxElevationBoundM());
}

RayTerrain::RayTerrain(const Scene& scene, const PatchGeometry& g, const VisibilitySource& source, double twoRe)
    : RayTerrain(scene, g, source.altM, twoRe)
{
    infinite_ = source.atInfinity;
    tanElev_ = source.tanElevation;
}

RayTerrain::Trace RayTerrain::traceFrom(double ox, double oy, double ux, double uy, double step, int n, double sAtOrigin) const
{
    Trace t;
    // Post coordinates of the ray's end, for bounding the terrain still ahead.
    double endCol = 0, endRow = 0;
    const bool bounded = dem_ && dem_->toPost(g_.xyToLatLon(ox + n * step * ux, oy + n * step * uy), endCol, endRow);
    std::vector<LatLon> pts;
    std::vector<ElevationSample> el(kChunk);
    std::vector<double> col(kChunk), row(kChunk), exactCol, exactRow;
    std::vector<std::size_t> exactAt;
    std::optional<DemSampler> sampler;
    if (dem_) sampler.emplace(*dem_);
    // The lowest tangent any terrain (at most hmax) could have at a distance in [d0, d1]:
    // f(d) = (A - hmax) / d + d / 2R is convex, so its minimum is at an end or at sqrt(2R (A - hmax)).
    auto lowestPossible = [&](double d0, double d1, double hmax) {
        // At infinity the surface can stand at most hmax above the sun-ray family at the nearest
        // remaining sample, whose light coordinate is the largest left (curvature only lowers it).
        if (infinite_) return -(hmax + (sAtOrigin - d0) * tanElev_);
        auto f = [&](double d) { return (altM_ - hmax) / d + (twoRe_ > 0 ? d / twoRe_ : 0.0); };
        double m = std::min(f(d0), f(d1));
        if (twoRe_ > 0 && altM_ > hmax) {
            const double ds = std::sqrt(twoRe_ * (altM_ - hmax));
            if (ds > d0 && ds < d1) m = std::min(m, f(ds));
        }
        return m;
    };
    double lastCol = 0, lastRow = 0;
    std::optional<Dem::BoundAhead> ahead;
    for (int k0 = 0; k0 < n; k0 += kChunk) {
        if (t.tanMin < 1e299) {
            // The bound ahead from the ray's first chunk on, walked once (Dem::BoundAhead); where
            // the last sample's post coordinates are unknown (a failed projection), the DEM's
            // maximum.
            const bool known = std::isfinite(lastCol) && std::isfinite(lastRow);
            if (bounded && k0 > 0 && known && !ahead) ahead = dem_->boundAhead(lastCol, lastRow, endCol, endRow);
            const double hmax = ahead && known ? ahead->from(lastCol, lastRow) : hmax_;
            if (lowestPossible((k0 + 1) * step, n * step, hmax) >= t.tanMin) {
                t.skipped = n - k0;
                break;
            }
        }
        const int m = std::min(kChunk, n - k0);
        const double d0 = k0 * step;
        if (sampler) {
            // Post coordinates exact at the knots (from the fan's lattice where it holds them),
            // linear between (kRayKnotEvery above).
            pts.clear();
            exactAt.clear();
            const std::vector<int> at = knotIndices(m, kRayKnotEvery);
            std::vector<double> ac(at.size()), ar(at.size());
            for (std::size_t j = 0; j < at.size(); ++j) {
                const double d = d0 + (at[j] + 1) * step;
                const double x = ox + d * ux, y = oy + d * uy;
                if (fan_ && !infinite_ && fan_->post(x, y, ac[j], ar[j])) continue;
                pts.push_back(g_.xyToLatLon(x, y));
                exactAt.push_back(j);
            }
            if (!pts.empty()) {
                exactCol.resize(pts.size());
                exactRow.resize(pts.size());
                dem_->toPostMany(pts.data(), pts.size(), exactCol.data(), exactRow.data());
                for (std::size_t e = 0; e < exactAt.size(); ++e) {
                    ac[exactAt[e]] = exactCol[e];
                    ar[exactAt[e]] = exactRow[e];
                }
            }
            auto lerp = [](double a, double b, double f) { return a + f * (b - a); };
            fillBetweenKnots(at, ac, col.data(), lerp);
            fillBetweenKnots(at, ar, row.data(), lerp);
            sampler->atMany(m, col.data(), row.data(), el.data());
            lastCol = col[m - 1];
            lastRow = row[m - 1];
        } else {
            rayPoints(g_, ox + d0 * ux, oy + d0 * uy, ux, uy, step, m, pts);
            scene_.elevations(pts.data(), m, el.data());
        }
        if (infinite_)
            for (int k = 0; k < m; ++k) {
                const double d = (k0 + k + 1) * step;
                const double px = ox + d * ux, py = oy + d * uy;
                t.tanMin = std::min(t.tanMin, sunTangent(el[k].elevationM, px, py, sAtOrigin - d, tanElev_, twoRe_));
            }
        else t.tanMin = std::min(t.tanMin, lowestDepressionTangent(el.data(), m, k0, step, altM_, twoRe_));
        for (int k = 0; k < m; ++k)
            if (!el[k].onDem) t.offDemM += step;
        t.samples += m;
        t.lengthM += m * step;
    }
    return t;
}

void rayPoints(const PatchGeometry& g, double x0, double y0, double ux, double uy, double step, int n, std::vector<LatLon>& out)
{
    out.resize(n);
    if (n <= 0) return;
    const std::vector<int> at = knotIndices(n, kRayKnotEvery);
    std::vector<LatLon> exact;
    for (int k : at) {
        const double d = (k + 1) * step;
        exact.push_back(g.xyToLatLon(x0 + d * ux, y0 + d * uy));
    }
    fillBetweenKnots(at, exact, out.data(), [](LatLon a, LatLon b, double f) {
        return LatLon{a.latDeg + f * (b.latDeg - a.latDeg), wrapLon(a.lonDeg + f * wrap180(b.lonDeg - a.lonDeg))};
    });
}

InterveningResult traceIntervening(const Scene& scene, const PatchGeometry& g, const ShadowParams& p, const Progress* progress)
{
    const int N = g.grid();
    const int rays = p.rays <= 0 ? N : std::max(2, p.rays);
    const double half = g.sideM() / 2;
    const double altM = g.radarAltM();
    const double twoRe = g.twoEffectiveRadiusM(earthModelOf(p));
    const Dem& dem = demForPatch(scene, g);
    const double step = dem.postSpacingM() / p.raySamplesPerPost; // 0.1..8, checked by validateRequest

    InterveningResult res;
    res.rayTangents.assign(rays, 1e300);
    // Ray end points on the near edge (y = -half): the report's equally spaced rays span the
    // edge corner to corner; one ray per column ends at each column centre.
    std::vector<double> endX(rays);
    for (int j = 0; j < rays; ++j) endX[j] = p.rays <= 0 ? g.crossRangeOfColumnM(j) : -half + j * (2 * half) / (rays - 1);
    std::vector<double> offLen(rays, 0.0), totalLen(rays, 0.0);
    std::vector<int> samples(rays, 0);
    const RayTerrain terrain(scene, g, altM, twoRe);
    std::vector<int> skipped(rays, 0);
    cv::parallel_for_(cv::Range(0, rays), [&](const cv::Range& range) {
        for (int j = range.start; j < range.end; ++j) {
            const double ex = endX[j], ey = -half;
            const double L = std::hypot(ex - g.radarX(), ey - g.radarY());
            if (L <= step) continue; // the radar is at (or inside) the near edge: nothing between
            const int n = static_cast<int>(std::floor(L / step));
            const RayTerrain::Trace t = terrain.trace((ex - g.radarX()) / L, (ey - g.radarY()) / L, step, n);
            res.rayTangents[j] = t.tanMin;
            offLen[j] = t.offDemM;
            totalLen[j] = n * step;
            samples[j] = t.samples;
            skipped[j] = t.skipped;
            checkCancel(progress);
        }
    });
    double off = 0, tot = 0;
    for (int j = 0; j < rays; ++j) {
        off += offLen[j];
        tot += totalLen[j];
        res.samples += samples[j];
        res.skipped += skipped[j];
    }
    res.offDemFraction = tot > 0 ? off / tot : 0.0;
    // Interpolate the ray tangents to the column centres (linear across the near edge).
    res.columnTangents.resize(N);
    for (int c = 0; c < N; ++c) {
        if (p.rays <= 0) {
            res.columnTangents[c] = res.rayTangents[c];
            continue;
        }
        const double x = g.crossRangeOfColumnM(c);
        const double f = (x + half) / (2 * half) * (rays - 1);
        const int a = std::clamp(static_cast<int>(std::floor(f)), 0, rays - 2);
        const double t = f - a;
        const double ta = res.rayTangents[a], tb = res.rayTangents[a + 1];
        res.columnTangents[c] = (ta > 1e299 || tb > 1e299) ? std::min(ta, tb) : ta + t * (tb - ta);
    }
    return res;
}

ShadowResult computeShadows(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const ShadowParams& p, const Progress* progress,
                            double fromPercent, double toPercent)
{
    const int N = g.grid();
    ShadowResult res;

    // Intrapatch terrain: the report's coarse nearest-post grid expanded by bilinear
    // interpolation, or the plan view's full-resolution bilinear terrain.
    if (p.intrapatchGrid > 0) {
        const int m = std::clamp(p.intrapatchGrid, 2, N);
        const Dem& dem = demForPatch(scene, g);
        cv::Mat coarse(m, m, CV_32F);
        for (int a = 0; a < m; ++a)
            for (int b = 0; b < m; ++b) {
                const LatLon q = g.pixelToLatLon((a + 0.5) * N / m, (b + 0.5) * N / m);
                double col = 0, row = 0;
                dem.toPost(q, col, row);
                const int ci = static_cast<int>(std::lround(col)), ri = static_cast<int>(std::lround(row));
                const bool on = ci >= 0 && ri >= 0 && ci < dem.width() && ri < dem.height();
                coarse.at<float>(a, b) = on ? dem.post(ci, ri) : static_cast<float>(dem.voidPolicy().fallbackElevationM);
            }
        cv::resize(coarse, res.intrapatchTerrain, cv::Size(N, N), 0, 0, cv::INTER_LINEAR);
    } else {
        res.intrapatchTerrain = pv.elevation;
    }
    // The surface the rays meet: terrain and feature tops. With every height 0 m it is the
    // terrain itself, shared, not a 4 MB sum of zeros (the same values).
    cv::Mat surface = pv.noHeight ? res.intrapatchTerrain : sumOf(res.intrapatchTerrain, pv.height);
    const ReleaseOnUnwind release(surface, res); // a cancel frees them off this thread (base/ReleaseOnUnwind.h)

    if (p.sweep != SweepKind::Parallel) {
        // What stands just outside the patch shades it too (patch/OuterFeatures.h).
        OuterFeatures outer = outerFeatureTops(scene, g, surface);
        const ReleaseOnUnwind releaseOuter(outer);
        RadialOptions opt;
        opt.outer = &outer;
        const RadialShadowResult rad = radialShadows(scene, g, surface, p, progress, fromPercent, toPercent, opt);
        res.outerFeatures = outer.features;
        res.outerMarginPx = outer.margin;
        res.outerReachM = outer.reachM;
        res.outerCapped = outer.capped;
        res.raysShadedByOuter = rad.raysShadedByOuter;
        res.mask = rad.mask;
        res.intervening.offDemFraction = rad.offDemFraction;
        res.shadowedByIntervening = rad.hiddenByIntervening;
        res.intervening.skipped = rad.skippedSamples;
        res.intervening.samples = rad.samples;
        res.intervening.rayTangents.assign(rad.interveningRays, 0.0);
        res.intrapatchSkipped = rad.intrapatchSkipped;
        res.rayStride = rad.rayStride;
        res.intrapatchSamples = rad.intrapatchSamples;
    } else {
        res.intervening = traceIntervening(scene, g, p, progress);
        parallelSweep(g, surface, p, res);
    }
    checkCancel(progress);
    res.shadowedPixels = N * N - cv::countNonZero(res.mask);
    res.interveningOccludes = res.shadowedByIntervening > 0;

    res.smoothed = filterMask(res.mask, normalizedKernel(p.smoothRows, p.smoothCols, p.smoothKernel, "shadow.smoothKernel"));
    return res;
}

} // namespace sarsnap::core
