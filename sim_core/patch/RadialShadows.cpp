#include "patch/RadialShadows.h"

#include "base/Units.h"
#include "patch/PlanView.h"
#include "patch/Shadows.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sarsnap::core {

namespace {

/// Bilinear on a CV_32F grid at fractional pixel coordinates (pixel centres at +0.5), clamped.
float bilinear(const cv::Mat& m, double row, double col)
{
    const double r = std::clamp(row - 0.5, 0.0, m.rows - 1.0), c = std::clamp(col - 0.5, 0.0, m.cols - 1.0);
    const int r0 = std::min(static_cast<int>(r), m.rows - 2), c0 = std::min(static_cast<int>(c), m.cols - 2);
    const double fy = r - r0, fx = c - c0;
    const float* a = m.ptr<float>(r0);
    const float* b = m.ptr<float>(r0 + 1);
    return static_cast<float>((1 - fy) * ((1 - fx) * a[c0] + fx * a[c0 + 1]) + fy * ((1 - fx) * b[c0] + fx * b[c0 + 1]));
}

/// Distance along a ray (origin o, unit direction u) at which it enters the square |x|,|y| <= h;
/// returns false if it misses. t0 is clamped at 0 (radar inside the patch).
bool enterSquare(double ox, double oy, double ux, double uy, double h, double& t0, double& t1)
{
    t0 = 0;
    t1 = 1e300;
    for (int axis = 0; axis < 2; ++axis) {
        const double o = axis == 0 ? ox : oy, u = axis == 0 ? ux : uy;
        if (std::abs(u) < 1e-15) {
            if (o < -h || o > h) return false;
            continue;
        }
        double a = (-h - o) / u, b = (h - o) / u;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t1 > t0;
}

} // namespace

RadialShadowResult radialShadows(const Scene& scene, const PatchGeometry& g, const cv::Mat& surface, const ShadowParams& p,
                                 const Progress* progress, double fromPercent, double toPercent, const RadialOptions& options)
{
    return visibilityMask(scene, g, surface, VisibilitySource::radarOf(g), p, progress, fromPercent, toPercent, options);
}

RadialShadowResult visibilityMask(const Scene& scene, const PatchGeometry& g, const cv::Mat& surface, const VisibilitySource& src,
                                  const ShadowParams& p, const Progress* progress, double fromPercent, double toPercent,
                                  const RadialOptions& options)
{
    const double maxDistanceM = src.atInfinity ? 0.0 : options.maxDistanceM;
    const int N = g.grid();
    const double pix = g.pixelSizeM(), half = g.sideM() / 2;
    const double ox = src.x, oy = src.y, A = src.altM;
    const double twoRe = g.twoEffectiveRadiusM(earthModelOf(p));
    // A source at infinity: rays across the light (coordinate w along n = (-uy, ux)) one pixel
    // apart, pixels ordered along it by the light coordinate s measured from s0, a line just
    // before the patch (so every distance is positive).
    const bool inf = src.atInfinity;
    const double lx = src.ux, ly = src.uy, nx = -src.uy, ny = src.ux;
    const double s0 = -half * (std::abs(lx) + std::abs(ly)) - pix;
    // Angular range of the patch seen from the radar (angles clockwise from +y, the line of
    // sight), the whole circle when the radar is over the patch.
    const bool inside = !inf && std::abs(ox) <= half + pix && std::abs(oy) <= half + pix;
    // The usual case, the radar beyond the near edge: rays are spaced evenly in their slope
    // s = dx / dy (one pixel apart at the far edge), and visiting pixels from the near row to
    // the far row fills every ray's bin already sorted by distance. Otherwise (the radar over
    // the patch or beside it) rays are spaced evenly in angle over whatever arc the patch covers
    // and each bin is sorted.
    const bool below = !inf && oy < -half - pix;
    double dmax = 0, amin = 1e9, amax = -1e9;
    for (double cx : {-half, half})
        for (double cy : {-half, half}) {
            dmax = std::max(dmax, std::hypot(cx - ox, cy - oy));
            const double a = inf ? cx * nx + cy * ny : below ? (cx - ox) / (cy - oy) : std::atan2(cx - ox, cy - oy);
            amin = std::min(amin, a);
            amax = std::max(amax, a);
        }
    if (inside) { amin = -kPi; amax = kPi; }
    if (maxDistanceM > 0) dmax = std::min(dmax, maxDistanceM);
    // One pixel at the far edge or corner (at infinity: one pixel across the light).
    const double spacing = inf ? pix : below ? pix / (half - oy) : pix / dmax;
    const int rays = std::max(2, static_cast<int>(std::ceil((amax - amin) / spacing)) + 1);
    const double step = (amax - amin) / (rays - 1);

    std::vector<int> rayOf(static_cast<std::size_t>(N) * N);
    std::vector<float> distOf(rayOf.size());
    std::vector<int> count(rays + 1, 0);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rr) {
        for (int r = rr.start; r < rr.end; ++r) {
            double x = 0, y = 0;
            g.pixelToXY(r + 0.5, 0.5, x, y);
            const double dy = y - oy;
            for (int c = 0; c < N; ++c) {
                const double dx = x + c * pix - ox;
                const std::size_t i = static_cast<std::size_t>(r) * N + c;
                if (inf) {
                    const double px = x + c * pix;
                    rayOf[i] = std::clamp(static_cast<int>(std::lround((px * nx + y * ny - amin) / step)), 0, rays - 1);
                    distOf[i] = static_cast<float>(px * lx + y * ly - s0);
                    continue;
                }
                const double a = below ? dx / dy : std::atan2(dx, dy);
                rayOf[i] = std::clamp(static_cast<int>(std::lround((a - amin) / step)), 0, rays - 1);
                distOf[i] = static_cast<float>(std::sqrt(dx * dx + dy * dy));
            }
        }
    });
    for (int k : rayOf) ++count[k + 1];
    std::partial_sum(count.begin(), count.end(), count.begin());
    std::vector<int> order(rayOf.size());
    if (inf) {
        // Rows and columns visited in the light's direction fill each ray's bin nearly sorted by
        // the light coordinate (out of order only between neighbours of one row or column), so
        // an insertion sort per bin below costs about one pass.
        std::vector<int> fill(count.begin(), count.end() - 1);
        const bool rowsUp = ly > 0; // light towards far range: from the last row to the first
        const bool colsRight = lx > 0;
        for (int k = 0; k < N; ++k) {
            const int r = rowsUp ? N - 1 - k : k;
            for (int j = 0; j < N; ++j) {
                const int c = colsRight ? j : N - 1 - j;
                const int i = r * N + c;
                order[fill[rayOf[i]]++] = i;
            }
        }
    } else {
        std::vector<int> fill(count.begin(), count.end() - 1);
        for (int r = N - 1; r >= 0; --r) // near to far
            for (int c = 0; c < N; ++c) {
                const int i = r * N + c;
                order[fill[rayOf[i]]++] = i;
            }
    }

    const Dem& dem = demForPatch(scene, g);
    const double demStep = dem.postSpacingM() / p.raySamplesPerPost; // 0.1..8, checked by validateRequest
    // Inside the patch: half-pixel steps (or half-post, on a DEM finer than the pixels), and
    // finer again with raySamplesPerPost > 1 (the reference).
    const double inStep = options.surfaceStepM > 0 ? options.surfaceStepM
                                                   : std::min(pix, dem.postSpacingM()) * 0.5 / std::max(1.0, p.raySamplesPerPost);
    RadialShadowResult res;
    res.rays = rays;
    res.mask.create(N, N, CV_8U);
    if (maxDistanceM > 0) res.mask.setTo(0);
    std::vector<double> offLen(rays, 0), totLen(rays, 0);
    std::vector<int> hidden(rays, 0);

    const RayTerrain terrain(scene, g, src, twoRe);
    // At infinity a ray is traced back towards the source until no terrain could rise above it
    // (the early stop), and at most this far: the highest terrain seen from the lowest surface
    // point of the patch at the source's elevation, and never beyond 200 km.
    double maxBackM = 0;
    if (inf) {
        double hmin = 0, hmaxPatch = 0, hmaxScene = -1e300;
        cv::minMaxLoc(surface, &hmin, &hmaxPatch);
        for (const auto& d : scene.dems()) hmaxScene = std::max(hmaxScene, d->maxElevationBoundM());
        maxBackM = std::min(2e5, std::max(0.0, std::max(hmaxScene, hmaxPatch) - hmin) / std::max(src.tanElevation, 1e-4));
    }
    std::vector<int> skipped(rays, 0), taken(rays, 0);
    ProgressBand band(progress, fromPercent, toPercent, rays);
    cv::parallel_for_(cv::Range(0, rays), [&](const cv::Range& range) {
        for (int k = range.start; k < range.end; ++k) {
            if (!band.advance()) return; // cancelled: the stage throws below, on its own thread
            const int b = count[k], e = count[k + 1];
            if (b == e) continue;
            if (inf) {
                for (int q = b + 1; q < e; ++q) { // insertion sort of a nearly sorted bin
                    const int v = order[q];
                    int w = q - 1;
                    for (; w >= b && distOf[order[w]] > distOf[v]; --w) order[w + 1] = order[w];
                    order[w + 1] = v;
                }
            } else if (!below) {
                std::sort(order.begin() + b, order.begin() + e, [&](int i, int j) { return distOf[i] < distOf[j]; });
            }
            const double a = amin + k * step;
            const double un = below ? 1.0 / std::sqrt(1 + a * a) : 0.0;
            const double ux = inf ? lx : below ? a * un : std::sin(a), uy = inf ? ly : below ? un : std::cos(a);
            // The ray's origin: the radar, or at infinity the point of the ray at s = 0.
            const double rox = inf ? a * nx + s0 * lx : ox, roy = inf ? a * ny + s0 * ly : oy;
            double t0 = 0, t1 = 0;
            if (!enterSquare(rox, roy, ux, uy, half, t0, t1)) { t0 = distOf[order[b]]; t1 = distOf[order[e - 1]]; }
            // Intervening terrain: DEM samples from the radar to the patch edge (at infinity:
            // from the patch edge back towards the source).
            double tanMin = 1e300;
            const int n = inf ? static_cast<int>(std::ceil(maxBackM / demStep)) : static_cast<int>(std::floor(t0 / demStep));
            if (n > 0) {
                const RayTerrain::Trace t = inf ? terrain.traceFrom(rox + t0 * ux, roy + t0 * uy, -ux, -uy, demStep, n, t0)
                                                : terrain.trace(ux, uy, demStep, n);
                tanMin = t.tanMin;
                offLen[k] = t.offDemM;
                totLen[k] = n * demStep;
                skipped[k] = t.skipped;
                taken[k] = t.samples;
            }
            const double entryTan = tanMin;
            // Through the patch: half-pixel steps on the surface, answering the ray's pixels in
            // order of distance.
            double d = std::max(t0, inStep);
            for (int q = b; q < e; ++q) {
                const int i = order[q];
                const double dp = distOf[i];
                if (maxDistanceM > 0 && dp > maxDistanceM) break; // the bin is sorted by distance
                // Advance the horizon up to (not including) the pixel's own neighbourhood.
                for (; d < dp - 0.5 * inStep; d += inStep) {
                    double rr = 0, cc = 0;
                    const double px = rox + d * ux, py = roy + d * uy;
                    g.xyToPixel(px, py, rr, cc);
                    const double h = bilinear(surface, rr, cc);
                    tanMin = std::min(tanMin, inf ? sunTangent(h, px, py, d, src.tanElevation, twoRe) : depressionTangent(A, h, d, twoRe));
                }
                const int r = i / N, c = i % N;
                if (dp < 1e-6 && !inf) { res.mask.at<std::uint8_t>(r, c) = 1; continue; }
                // The pixel is judged at the ray's own point at its distance (within half a pixel
                // of its centre), so horizon and target come from one profile: judging the centre
                // against a laterally offset profile would shadow pixels on side slopes by
                // themselves.
                double rr = 0, cc = 0;
                const double px = rox + dp * ux, py = roy + dp * uy;
                g.xyToPixel(px, py, rr, cc);
                const double h = bilinear(surface, rr, cc);
                const double t = inf ? sunTangent(h, px, py, dp, src.tanElevation, twoRe) : depressionTangent(A, h, dp, twoRe);
                const bool lit = t <= tanMin + 1e-12;
                res.mask.at<std::uint8_t>(r, c) = lit ? 1 : 0;
                if (!lit && t > entryTan) ++hidden[k];
            }
        }
    });
    checkCancel(progress);
    double off = 0, tot = 0;
    for (int k = 0; k < rays; ++k) {
        off += offLen[k];
        tot += totLen[k];
        res.hiddenByIntervening += hidden[k];
        res.skippedSamples += skipped[k];
        res.samples += taken[k];
    }
    res.offDemFraction = tot > 0 ? off / tot : 0;
    return res;
}

} // namespace sarsnap::core
