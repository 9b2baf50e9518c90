#include "Shadows.h"

#include "Error.h"
#include "PatchSampling.h"
#include "RadialShadows.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

namespace {

double twoEffectiveRadius(const PatchGeometry& g, const ShadowParams& p)
{
    if (!p.curvature) return 0.0;
    EarthModel e;
    e.kFactor = p.kFactor;
    return 2.0 * g.effectiveRadiusM(e);
}

cv::Mat kernelOf(int rows, int cols, const std::vector<double>& k, const char* name)
{
    if (rows < 1 || cols < 1 || static_cast<int>(k.size()) != rows * cols)
        throw InputError(describe("params", name, "kernel needs rows x cols = " + std::to_string(rows * cols) +
                                                      " values, got " + std::to_string(k.size())));
    double sum = 0;
    for (double v : k) {
        if (!std::isfinite(v)) throw InputError(describe("params", name, "kernel holds a value that is not finite"));
        sum += v;
    }
    if (std::abs(sum) < 1e-12) throw InputError(describe("params", name, "kernel sums to zero (it would black out the image)"));
    cv::Mat m(rows, cols, CV_64F);
    for (int i = 0; i < rows * cols; ++i) m.at<double>(i / cols, i % cols) = k[i] / sum;
    return m;
}

/// The report's intrapatch sweep: one front-to-back pass per column, starting from the
/// column's interpolated intervening tangent.
void parallelSweep(const PatchGeometry& g, const cv::Mat& surface, const ShadowParams& p, ShadowResult& res)
{
    const int N = g.grid();
    const double altM = g.radarAltM();
    const double twoRe = twoEffectiveRadius(g, p);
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
                    if (d <= 1e-6) { res.mask.at<std::uint8_t>(r, c) = 1; continue; } // under the radar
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

} // namespace

RayTerrain::RayTerrain(const Scene& scene, const PatchGeometry& g) : scene_(scene)
{
    if (scene.dems().size() != 1) return;
    dem_ = scene.dems().front().get();
    const double half = g.sideM() / 2;
    std::vector<LatLon> hull = {g.request().ownship.position};
    for (double x : {-half, 0.0, half})
        for (double y : {-half, 0.0, half}) hull.push_back(g.xyToLatLon(x, y));
    std::vector<double> col(hull.size()), row(hull.size());
    dem_->toPostMany(hull.data(), hull.size(), col.data(), row.data());
    double c0 = 1e300, c1 = -1e300, r0 = 1e300, r1 = -1e300;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        if (!std::isfinite(col[i]) || !std::isfinite(row[i])) return;
        c0 = std::min(c0, col[i]); c1 = std::max(c1, col[i]);
        r0 = std::min(r0, row[i]); r1 = std::max(r1, row[i]);
    }
    // A margin for the curvature of rays in post space (a few posts over 40 nmi).
    const double m = 8 + 0.02 * std::max(c1 - c0, r1 - r0);
    const int x0 = static_cast<int>(std::floor(std::max(c0 - m, -1.0))), y0 = static_cast<int>(std::floor(std::max(r0 - m, -1.0)));
    const int x1 = static_cast<int>(std::ceil(std::min(c1 + m, dem_->width() + 0.0))), y1 = static_cast<int>(std::ceil(std::min(r1 + m, dem_->height() + 0.0)));
    if (x1 <= x0 || y1 <= y0 || static_cast<double>(x1 - x0) * (y1 - y0) > 64e6) return;
    window_ = readDemWindow(*dem_, x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    useWindow_ = true;
}

void RayTerrain::sample(const LatLon* points, std::size_t n, ElevationSample* out) const
{
    if (!useWindow_) {
        scene_.elevations(points, n, out);
        return;
    }
    std::vector<double> col(n), row(n);
    dem_->toPostMany(points, n, col.data(), row.data());
    for (std::size_t i = 0; i < n; ++i) {
        const double cc = col[i], rr = row[i];
        const bool on = std::isfinite(cc) && cc >= -0.5 && rr >= -0.5 && cc <= dem_->width() - 0.5 && rr <= dem_->height() - 0.5;
        const bool inWindow = on && cc >= window_.col0 && rr >= window_.row0 && cc <= window_.col0 + window_.width - 1 &&
                              rr <= window_.row0 + window_.height - 1;
        if (!inWindow) {
            out[i] = on ? dem_->sample(points[i]) : ElevationSample{dem_->voidPolicy().fallbackElevationM, false, true};
            continue;
        }
        bool fb = false;
        out[i].elevationM = window_.bilinear(std::clamp(cc, 0.0, dem_->width() - 1.0), std::clamp(rr, 0.0, dem_->height() - 1.0), fb);
        out[i].onDem = true;
        out[i].fallback = fb;
    }
}

void rayPoints(const PatchGeometry& g, double x0, double y0, double ux, double uy, double step, int n,
               std::vector<LatLon>& out)
{
    out.resize(n);
    if (n <= 0) return;
    constexpr int kExactEvery = 32;
    auto exact = [&](int k) { const double d = (k + 1) * step; return g.xyToLatLon(x0 + d * ux, y0 + d * uy); };
    int a = 0;
    out[0] = exact(0);
    while (a < n - 1) {
        const int b = std::min(a + kExactEvery, n - 1);
        out[b] = exact(b);
        const double dlon = wrap180(out[b].lonDeg - out[a].lonDeg);
        for (int k = a + 1; k < b; ++k) {
            const double f = static_cast<double>(k - a) / (b - a);
            out[k] = {out[a].latDeg + f * (out[b].latDeg - out[a].latDeg), wrapLon(out[a].lonDeg + f * dlon)};
        }
        a = b;
    }
}

InterveningResult traceIntervening(const Scene& scene, const PatchGeometry& g, const ShadowParams& p, const Progress* progress)
{
    const int N = g.grid();
    const int rays = p.rays <= 0 ? N : std::max(2, p.rays);
    const double half = g.sideM() / 2;
    const double altM = g.radarAltM();
    const double twoRe = twoEffectiveRadius(g, p);
    const Dem& dem = demForPatch(scene, g);
    const double step = dem.postSpacingM() / std::max(0.1, p.raySamplesPerPost);

    InterveningResult res;
    res.rayTangents.assign(rays, 1e300);
    // Ray end points on the near edge (y = -half): the report's equally spaced rays span the
    // edge corner to corner; one ray per column ends at each column centre.
    std::vector<double> endX(rays);
    for (int j = 0; j < rays; ++j)
        endX[j] = p.rays <= 0 ? g.crossRangeOfColumnM(j) : -half + j * (2 * half) / (rays - 1);
    std::vector<double> offLen(rays, 0.0), totalLen(rays, 0.0);
    std::vector<int> samples(rays, 0);
    const RayTerrain terrain(scene, g);
    cv::parallel_for_(cv::Range(0, rays), [&](const cv::Range& range) {
        std::vector<LatLon> pts;
        std::vector<ElevationSample> el;
        std::vector<double> dist;
        for (int j = range.start; j < range.end; ++j) {
            const double ex = endX[j], ey = -half;
            const double L = std::hypot(ex - g.radarX(), ey - g.radarY());
            if (L <= step) continue; // the radar is at (or inside) the near edge: nothing between
            const int n = static_cast<int>(std::floor(L / step));
            dist.resize(n);
            for (int k = 0; k < n; ++k) dist[k] = (k + 1) * step;
            rayPoints(g, g.radarX(), g.radarY(), (ex - g.radarX()) / L, (ey - g.radarY()) / L, step, n, pts);
            el.resize(n);
            terrain.sample(pts.data(), n, el.data());
            double tmin = 1e300, off = 0;
            for (int k = 0; k < n; ++k) {
                tmin = std::min(tmin, depressionTangent(altM, el[k].elevationM, dist[k], twoRe));
                if (!el[k].onDem) off += step;
            }
            res.rayTangents[j] = tmin;
            offLen[j] = off;
            totalLen[j] = n * step;
            samples[j] = n;
            checkCancel(progress);
        }
    });
    double off = 0, tot = 0;
    for (int j = 0; j < rays; ++j) {
        off += offLen[j];
        tot += totalLen[j];
        res.samples += samples[j];
    }
    res.offDemFraction = tot > 0 ? off / tot : 0.0;
    // Interpolate the ray tangents to the column centres (linear across the near edge).
    res.columnTangents.resize(N);
    for (int c = 0; c < N; ++c) {
        if (p.rays <= 0) { res.columnTangents[c] = res.rayTangents[c]; continue; }
        const double x = g.crossRangeOfColumnM(c);
        const double f = (x + half) / (2 * half) * (rays - 1);
        const int a = std::clamp(static_cast<int>(std::floor(f)), 0, rays - 2);
        const double t = f - a;
        const double ta = res.rayTangents[a], tb = res.rayTangents[a + 1];
        res.columnTangents[c] = (ta > 1e299 || tb > 1e299) ? std::min(ta, tb) : ta + t * (tb - ta);
    }
    return res;
}

ShadowResult computeShadows(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const ShadowParams& p,
                            const Progress* progress)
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
    cv::Mat surface = res.intrapatchTerrain + pv.height;

    if (p.sweep == SweepKind::Radial) {
        const RadialShadowResult rad = radialShadows(scene, g, surface, p);
        res.mask = rad.mask;
        res.intervening.offDemFraction = rad.offDemFraction;
        res.intervening.rayTangents.assign(rad.rays, 0.0); // one radial ray per pixel of arc
        res.shadowedByIntervening = rad.hiddenByIntervening;
    } else {
        res.intervening = traceIntervening(scene, g, p, progress);
        parallelSweep(g, surface, p, res);
    }
    checkCancel(progress);
    res.shadowedPixels = N * N - cv::countNonZero(res.mask);
    res.interveningOccludes = res.shadowedByIntervening > 0;

    cv::Mat mf;
    res.mask.convertTo(mf, CV_32F);
    cv::filter2D(mf, res.smoothed, CV_32F, kernelOf(p.smoothRows, p.smoothCols, p.smoothKernel, "shadow.smoothKernel"),
                 cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    return res;
}

} // namespace sarsnap::core
