#include "patch/RadialShadows.h"

#include "base/ReleaseOnUnwind.h"
#include "base/Units.h"
#include "patch/OuterFeatures.h"
#include "patch/PlanView.h"
#include "patch/RayFanLattice.h"
#include "patch/Shadows.h"
#include "patch/WavefrontSweep.h"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <numeric>
#include <optional>

namespace sarsnap::core {

namespace {

/// Bilinear at pixel coordinates (centres at +0.5), clamped; the sweep's inner loop, inlined.
inline float bilinearClamped(const float* data, std::size_t stride, int rows, int cols, double row, double col)
{
    const double r = std::clamp(row - 0.5, 0.0, rows - 1.0), c = std::clamp(col - 0.5, 0.0, cols - 1.0);
    const int r0 = std::min(static_cast<int>(r), rows - 2), c0 = std::min(static_cast<int>(c), cols - 2);
    const double fy = r - r0, fx = c - c0;
    const float* a = data + static_cast<std::size_t>(r0) * stride;
    const float* b = a + stride;
    return static_cast<float>((1 - fy) * ((1 - fx) * a[c0] + fx * a[c0 + 1]) + fy * ((1 - fx) * b[c0] + fx * b[c0 + 1]));
}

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
    if (inside) {
        amin = -kPi;
        amax = kPi;
    }
    if (maxDistanceM > 0) dmax = std::min(dmax, maxDistanceM);
    // One pixel at the far edge or corner (at infinity: one pixel across the light).
    const double spacing = inf ? pix : below ? pix / (half - oy) : pix / dmax;
    const int rays = std::max(2, static_cast<int>(std::ceil((amax - amin) / spacing)) + 1);
    const double step = (amax - amin) / (rays - 1);
    // The usual geometry takes the wavefront over the rows (patch/WavefrontSweep.h) where asked:
    // the same rays over the intervening DEM, no per-pixel ray bins inside the patch.
    const bool wave = (inf || below) && maxDistanceM <= 0 && p.sweep == SweepKind::Wavefront && wavefrontApplies(g, inf, oy);
    auto rayOfSlope = [&](double a) { return std::clamp(static_cast<int>(std::floor((a - amin) / step + 0.5)), 0, rays - 1); };

    std::vector<int> rayOf(wave ? 0 : static_cast<std::size_t>(N) * N);
    std::vector<float> distOf(rayOf.size());
    std::vector<int> count(rays + 1, 0);
    if (!wave)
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
                    rayOf[i] = rayOfSlope(below ? dx / dy : std::atan2(dx, dy));
                    distOf[i] = static_cast<float>(std::sqrt(dx * dx + dy * dy));
                }
            }
        });
    for (int k : rayOf) ++count[k + 1];
    std::partial_sum(count.begin(), count.end(), count.begin());
    std::vector<int> order(rayOf.size());
    // A cancel frees the per-pixel arrays off this thread (base/ReleaseOnUnwind.h: the stop waited
    // for them).
    const ReleaseOnUnwind release(rayOf, distOf, order);
    if (wave) {
        // No bins.
    } else if (inf) {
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
    const double inStep =
        options.surfaceStepM > 0 ? options.surfaceStepM : std::min(pix, dem.postSpacingM()) * 0.5 / std::max(1.0, p.raySamplesPerPost);
    RadialShadowResult res;
    res.rays = rays;
    res.mask.create(N, N, CV_8U);
    const ReleaseOnUnwind releaseResult(res);
    if (maxDistanceM > 0) res.mask.setTo(0);
    std::vector<double> offLen(rays, 0), totLen(rays, 0);
    std::vector<int> hidden(rays, 0);

    RayTerrain terrain(scene, g, src, twoRe);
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
    // Where the DEM is coarser than the pixels, the intervening horizon does not change between
    // neighbouring pixel rays: `default` (raySamplesPerPost <= 1) traces one ray in `stride`, so
    // that traced rays are at most half a post apart where they enter the patch, and interpolates
    // the entry tangent linearly between them (the report's own rule across the near edge);
    // `reference` traces every ray.
    int stride = 1;
    if (below && p.raySamplesPerPost <= 1.0 && maxDistanceM <= 0) {
        const double lateralM = step * (-half - oy); // between neighbouring rays at the near edge
        stride = std::clamp(static_cast<int>(std::floor(0.5 * dem.postSpacingM() / std::max(lateralM, 1e-9))), 1, 64);
    }
    res.rayStride = stride;
    auto rayDir = [&](int k, double& ux, double& uy, double& rox, double& roy) {
        const double a = amin + k * step;
        const double un = below ? 1.0 / std::sqrt(1 + a * a) : 0.0;
        ux = inf ? lx : below ? a * un : std::sin(a);
        uy = inf ? ly : below ? un : std::cos(a);
        // The ray's origin: the radar, or at infinity the point of the ray at s = 0.
        rox = inf ? a * nx + s0 * lx : ox;
        roy = inf ? a * ny + s0 * ly : oy;
    };
    // Entry distance of ray k into the patch (from its origin); false when it misses the square.
    auto entry = [&](int k, double& t0) {
        double ux, uy, rox, roy, t1 = 0;
        rayDir(k, ux, uy, rox, roy);
        if (enterSquare(rox, roy, ux, uy, half, t0, t1)) return true;
        if (wave) { // a corner ray: where the square's nearest corner is along it
            t0 = 1e300;
            for (double cx : {-half, half})
                for (double cy : {-half, half}) t0 = std::min(t0, (cx - rox) * ux + (cy - roy) * uy);
            t0 = std::max(t0, 0.0);
            return true;
        }
        const int b = count[k], e = count[k + 1];
        if (b == e) return false;
        t0 = distOf[order[b]];
        return true;
    };
    // Intervening terrain: DEM samples from the radar to the patch edge (at infinity: from the
    // patch edge back towards the source), for the traced rays.
    std::vector<double> entryTan(rays, 1e300);
    std::vector<int> traced;
    for (int k = 0; k < rays; k += stride) traced.push_back(k);
    if (traced.back() != rays - 1) traced.push_back(rays - 1);
    res.interveningRays = static_cast<int>(traced.size());
    // The rays' knots from a lattice over the fan where that takes fewer projections than one a
    // knot (patch/RayFanLattice.h): a node every kFanNodeEvery samples, and at most that many
    // posts apart (coarser samples, raySamplesPerPost < 1, would make cells too large for the
    // lattice's tolerance), keeps it within its tolerance on a kilometre-scale cell.
    std::optional<RayFanLattice> fan;
    if (below && scene.dems().size() == 1) {
        constexpr int kFanNodeEvery = 16;
        const double spacingM = kFanNodeEvery * std::min(demStep, dem.postSpacingM());
        const double knots = static_cast<double>(traced.size()) * (-half - oy) / demStep / kRayKnotEvery;
        if (RayFanLattice::nodesFor(g, ox, oy, spacingM) < knots / 2) {
            fan.emplace(g, dem, ox, oy, spacingM);
            terrain.useFan(&*fan);
            res.fanCells = fan->cells();
            res.fanFailedCells = fan->failedCells();
        }
    }
    ProgressBand band(progress, fromPercent, toPercent, 2L * rays);
    auto traceRays = [&](const std::vector<int>& which) {
        cv::parallel_for_(cv::Range(0, static_cast<int>(which.size())), [&](const cv::Range& range) {
            for (int j = range.start; j < range.end; ++j) {
                if (!band.advance()) return;
                const int k = which[j];
                // Rays with no pixels of their own still matter when they carry neighbours' horizons.
                if (stride == 1 && !wave && count[k] == count[k + 1]) continue; // row order: every ray has pixels
                double t0 = 0;
                if (!entry(k, t0)) continue;
                double ux, uy, rox, roy;
                rayDir(k, ux, uy, rox, roy);
                const int n = inf ? static_cast<int>(std::ceil(maxBackM / demStep)) : static_cast<int>(std::floor(t0 / demStep));
                if (n <= 0) continue;
                const RayTerrain::Trace t =
                    inf ? terrain.traceFrom(rox + t0 * ux, roy + t0 * uy, -ux, -uy, demStep, n, t0) : terrain.trace(ux, uy, demStep, n);
                entryTan[k] = t.tanMin;
                offLen[k] = t.offDemM;
                totLen[k] = n * demStep;
                skipped[k] = t.skipped;
                taken[k] = t.samples;
            }
        });
        checkCancel(progress);
    };
    // Each interval's middle ray is traced as a check (below), in the same pass as the traced
    // rays: one wait for the threads, not two.
    std::vector<int> mids;
    for (std::size_t j = 0; stride > 1 && j + 1 < traced.size(); ++j)
        if (traced[j + 1] - traced[j] > 1) mids.push_back((traced[j] + traced[j + 1]) / 2);
    std::vector<int> firstPass(traced);
    firstPass.insert(firstPass.end(), mids.begin(), mids.end());
    traceRays(firstPass);
    if (stride > 1) {
        // Where an interval's middle ray departs from the line between its traced neighbours by
        // more than would move a shadow edge a quarter of a pixel (a pixel's own tangent changes
        // by about t p / d per pixel of range), every ray of the interval is traced; elsewhere the
        // horizon is linear between them.
        const double dNear = -half - oy;
        std::vector<int> refine;
        std::vector<char> exact(rays, 0);
        for (int k : mids) exact[k] = 1;
        for (std::size_t j = 0; j + 1 < traced.size(); ++j) {
            const int ka = traced[j], kb = traced[j + 1];
            if (kb - ka <= 1) continue;
            const int km = (ka + kb) / 2;
            const double ta = entryTan[ka], tb = entryTan[kb], tm = entryTan[km];
            bool ok = false;
            if (ta > 1e299 && tb > 1e299) ok = tm > 1e299;
            else if (ta < 1e299 && tb < 1e299 && tm < 1e299) {
                const double f = static_cast<double>(km - ka) / (kb - ka);
                ok = std::abs(tm - (ta + f * (tb - ta))) <= 0.25 * std::max(std::abs(ta), std::abs(tb)) * pix / dNear;
            }
            if (!ok)
                for (int k = ka + 1; k < kb; ++k)
                    if (k != km) refine.push_back(k);
        }
        for (int k : refine) exact[k] = 1;
        traceRays(refine);
        res.interveningRays += static_cast<int>(mids.size() + refine.size());
        // Linear through the traced rays (the ends and the middle of each interval).
        std::vector<int> knots;
        for (int k = 0; k < rays; ++k)
            if (exact[k] || k == 0 || k == rays - 1 || std::binary_search(traced.begin(), traced.end(), k)) knots.push_back(k);
        for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
            const int ka = knots[j], kb = knots[j + 1];
            const double ta = entryTan[ka], tb = entryTan[kb];
            for (int k = ka + 1; k < kb; ++k) {
                const double f = static_cast<double>(k - ka) / (kb - ka);
                entryTan[k] = (ta > 1e299 || tb > 1e299) ? std::min(ta, tb) : ta + f * (tb - ta);
            }
        }
    }

    // Inside the patch: the radar above every back-facing slope shades nothing by the patch's
    // own surface, so each pixel is judged against its ray's entry horizon alone.
    const bool selfShadow = inf || maxDistanceM > 0 || options.alwaysSweep || intrapatchCanShadow(g, surface, ox, oy, A, twoRe);
    res.intrapatchSkipped = !selfShadow;
    // The intervening rays' totals.
    auto tallyIntervening = [&] {
        double off = 0, tot = 0;
        for (int k = 0; k < rays; ++k) {
            off += offLen[k];
            tot += totLen[k];
            res.skippedSamples += skipped[k];
            res.samples += taken[k];
        }
        res.offDemFraction = tot > 0 ? off / tot : 0;
    };
    if (wave) {
        // Each ray's entry horizon with the feature tops in the frame before the patch.
        if (!inf && options.outer && !options.outer->empty()) {
            std::vector<char> shaded(rays, 0); // rays are independent: on every thread
            cv::parallel_for_(cv::Range(0, rays), [&](const cv::Range& range) {
                for (int k = range.start; k < range.end; ++k) {
                    double ux, uy, rox, roy, t0 = 0;
                    rayDir(k, ux, uy, rox, roy);
                    if (!entry(k, t0)) continue;
                    const double before = entryTan[k];
                    entryTan[k] = outerHorizon(*options.outer, g, rox, roy, A, twoRe, ux, uy, t0, inStep, entryTan[k]);
                    shaded[k] = entryTan[k] < before;
                }
            });
            res.raysShadedByOuter += static_cast<int>(std::count(shaded.begin(), shaded.end(), 1));
        }
        WavefrontInput in;
        in.geometry = &g;
        in.surface = &surface;
        in.twoRe = twoRe;
        in.selfShadow = selfShadow;
        in.atInfinity = inf;
        in.ox = ox;
        in.oy = oy;
        in.altM = A;
        in.lx = lx;
        in.ly = ly;
        in.tanElevation = src.tanElevation;
        in.s0 = s0;
        in.rayBase = amin;
        in.rayStep = step;
        in.entryTangent = &entryTan;
        const WavefrontResult w = wavefrontSweep(in, res.mask, band, rays);
        checkCancel(progress);
        res.intrapatchSamples = w.samples;
        res.hiddenByIntervening = w.hidden;
        tallyIntervening();
        return res;
    }
    const float* sdata = surface.ptr<float>(0);
    const std::size_t sstride = surface.step1();
    const double cN = N / 2.0;
    std::vector<long> inSamples(rays, 0);
    std::uint8_t* maskData = res.mask.ptr<std::uint8_t>(0); // continuous N x N, indexed as `order`
    const bool outerTop = !inf && options.outer && !options.outer->empty();
    const OuterFeatures* outer = options.outer;
    std::vector<int> shadedByOuter(rays, 0);
    cv::parallel_for_(cv::Range(0, rays), [&](const cv::Range& range) {
        std::vector<double> tanPrefix; // running minimum tangent after each half-pixel sample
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
            double ux, uy, rox, roy, t0 = 0;
            rayDir(k, ux, uy, rox, roy);
            if (!entry(k, t0)) t0 = distOf[order[b]];
            double eTan = entryTan[k];
            // Pixel coordinates along the ray are linear in the distance.
            const double c0 = rox / pix + cN, r0 = cN - roy / pix, dc = ux / pix, dr = -uy / pix;
            if (outerTop) {
                // Feature tops in the frame before the patch, from where the ray enters the frame
                // to where it enters the patch.
                const double before = eTan;
                eTan = outerHorizon(*outer, g, rox, roy, A, twoRe, ux, uy, t0, inStep, eTan);
                if (eTan < before) ++shadedByOuter[k];
            }
            // Through the patch: samples at half-pixel steps from dStart, their running minimum
            // tangent filled once per ray; a pixel at distance dp sees the samples before its
            // own neighbourhood (d < dp - inStep / 2).
            const double dStart = std::max(t0, inStep);
            double dLast = distOf[order[e - 1]];
            if (maxDistanceM > 0) dLast = std::min(dLast, maxDistanceM);
            const long nS = selfShadow ? std::max(0L, static_cast<long>(std::ceil((dLast - 0.5 * inStep - dStart) / inStep))) : 0;
            tanPrefix.resize(static_cast<std::size_t>(nS));
            // Two passes: the samples' tangents (independent, pipelined), then their running minimum.
            double* tp = tanPrefix.data();
            if (inf) {
                for (long q = 0; q < nS; ++q) {
                    const double d = dStart + q * inStep;
                    const double h = bilinearClamped(sdata, sstride, N, N, r0 + d * dr, c0 + d * dc);
                    tp[q] = sunTangent(h, rox + d * ux, roy + d * uy, d, src.tanElevation, twoRe);
                }
            } else {
                const double invTwoRe = twoRe > 0 ? 1.0 / twoRe : 0.0;
                for (long q = 0; q < nS; ++q) {
                    const double d = dStart + q * inStep;
                    const double h = bilinearClamped(sdata, sstride, N, N, r0 + d * dr, c0 + d * dc);
                    tp[q] = (A - h + d * d * invTwoRe) / d;
                }
            }
            double running = eTan;
            for (long q = 0; q < nS; ++q) tp[q] = running = std::min(running, tp[q]);
            inSamples[k] = nS;
            for (int q = b; q < e; ++q) {
                const int i = order[q];
                const double dp = distOf[i];
                if (maxDistanceM > 0 && dp > maxDistanceM) break; // the bin is sorted by distance
                if (dp < 1e-6 && !inf) {
                    maskData[i] = 1;
                    continue;
                }
                const long K = std::clamp(static_cast<long>(std::ceil((dp - 0.5 * inStep - dStart) / inStep)), 0L, nS);
                const double tanMin = K > 0 ? tanPrefix[K - 1] : eTan;
                // The pixel is judged at the ray's own point at its distance (within half a pixel
                // of its centre), so horizon and target come from one profile: judging the centre
                // against a laterally offset profile would shadow pixels on side slopes by
                // themselves.
                const double h = bilinearClamped(sdata, sstride, N, N, r0 + dp * dr, c0 + dp * dc);
                const double t =
                    inf ? sunTangent(h, rox + dp * ux, roy + dp * uy, dp, src.tanElevation, twoRe) : depressionTangent(A, h, dp, twoRe);
                const bool lit = t <= tanMin + 1e-12;
                maskData[i] = lit ? 1 : 0;
                if (!lit && t > eTan) ++hidden[k];
            }
        }
    });
    checkCancel(progress);
    tallyIntervening();
    for (int n : hidden) res.hiddenByIntervening += n;
    for (long n : inSamples) res.intrapatchSamples += n;
    for (int n : shadedByOuter) res.raysShadedByOuter += n;
    return res;
}

bool intrapatchCanShadow(const PatchGeometry& g, const cv::Mat& surface, double ox, double oy, double altM, double twoRe)
{
    const int N = surface.rows;
    const double pix = g.pixelSizeM(), half = g.sideM() / 2;
    if (std::abs(ox) <= half + pix && std::abs(oy) <= half + pix) return true;
    std::atomic<bool> can{false};
    cv::parallel_for_(cv::Range(0, N - 1), [&](const cv::Range& rr) {
        for (int r = rr.start; r < rr.end && !can.load(std::memory_order_relaxed); ++r) {
            const float* a = surface.ptr<float>(r);
            const float* b = surface.ptr<float>(r + 1);
            double x = 0, y = 0;
            g.pixelToXY(r + 1.0, 1.0, x, y); // the cell between pixel centres r, r + 1 and c, c + 1
            for (int c = 0; c + 1 < N; ++c) {
                const double cx = x + c * pix - ox, cy = y - oy;
                const double dist = std::sqrt(cx * cx + cy * cy); // hypot's care for overflow is not needed here, its cost is
                const double ux = cx / dist, uy = cy / dist;
                // Gradient bounds in the patch frame (x along columns, y against rows).
                const double gx0 = (a[c + 1] - a[c]) / pix, gx1 = (b[c + 1] - b[c]) / pix;
                const double gy0 = -(b[c] - a[c]) / pix, gy1 = -(b[c + 1] - a[c + 1]) / pix;
                const double back = -(std::min(gx0 * ux, gx1 * ux) + std::min(gy0 * uy, gy1 * uy));
                const double hmax = std::max(std::max(a[c], a[c + 1]), std::max(b[c], b[c + 1]));
                const double dfar = dist + pix; // farthest point of the cell, the lowest line of sight
                const double los = (altM - hmax) / dfar - (twoRe > 0 ? dfar / twoRe : 0.0);
                if (back >= 0.999 * los) {
                    can.store(true, std::memory_order_relaxed);
                    break;
                }
            }
        }
    });
    return can.load();
}

} // namespace sarsnap::core
