#include "sar/Incidence.h"

#include "base/CpuDispatch.h"
#include "base/Error.h"
#include "base/Horn.h"
#include "base/Units.h"
#include "sar/Stripes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace sarsnap::core {

double lookupTlu(const std::vector<double>& tlu, double v)
{
    if (tlu.empty()) return std::clamp(v, 0.0, 1.0);
    if (tlu.size() == 1) return tlu[0];
    const double x = std::clamp(v, 0.0, 1.0) * (tlu.size() - 1);
    const std::size_t a = std::min(static_cast<std::size_t>(x), tlu.size() - 2);
    const double f = x - a;
    return tlu[a] + f * (tlu[a + 1] - tlu[a]);
}

namespace {

/// I.N per pixel with the gradients of row r from gradRow(r, dzdx, dzdy), a callable filling
/// two arrays of doubles a column each.
template <typename GradFn>
cv::Mat incidenceDotWith(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth,
                         GradFn&& gradRow)
{
    const int N = surface.rows;
    const double pix = g.sideM() / N;
    cv::Mat out(N, N, CV_32F);
    const double H = g.radarAltM();
    const double Re = g.effectiveRadiusM(earth);
    // Collimated: one direction for all, from the patch centre.
    double cx = 0, cy = 0;
    const double cd = std::hypot(g.radarX(), g.radarY());
    const double cel = g.grazingDeg(cd, surface.at<float>(N / 2, N / 2), earth) * kDegToRad;
    if (cd > 1e-9) {
        cx = -g.radarX() / cd;
        cy = -g.radarY() / cd;
    }
    const double rX = g.radarX(), rY = g.radarY();
    const double ciX = -cx * std::cos(cel), ciY = -cy * std::cos(cel), ciZ = std::sin(cel);
    cv::parallel_for_(
        cv::Range(0, N),
        [&](const cv::Range& rows) SARSNAP_VECTOR_CLONES {
            // Rows in two passes: the gradients into buffers, then I.N in a loop without calls or
            // branches that the compiler vectorises (checked with -fopt-info-vec); the arithmetic is
            // the per-pixel one, operation for operation, so the values are the same.
            std::vector<double> gx(N), gy(N);
            for (int r = rows.start; r < rows.end; ++r) {
                const float* mid = surface.ptr<float>(r);
                float* o = out.ptr<float>(r);
                gradRow(r, gx.data(), gy.data());
                double x = 0, y = 0;
                g.pixelToXY(r + 0.5, 0.5, x, y);
                const double hy = rY - y, hy2 = hy * hy;
                const double* gxp = gx.data();
                const double* gyp = gy.data();
                if (p.collimated) {
                    // Unit vector towards the radar: opposite of the line of sight, up by the grazing
                    // angle at the centre.
                    for (int c = 0; c < N; ++c)
                        o[c] = static_cast<float>((-gxp[c] * ciX - gyp[c] * ciY + ciZ) / std::sqrt(gxp[c] * gxp[c] + gyp[c] * gyp[c] + 1));
                    continue;
                }
                // Direction to the antenna in the pixel's local frame on the effective sphere:
                // horizontal (Re + H) sin t, vertical (Re + H) cos t - (Re + h), with t = d / Re (flat
                // earth: d and H - h). No trigonometric call per pixel: t is below 0.01 rad within
                // 40 nmi, where the series below are exact to 1e-12.
                const double ReH = Re + H;
                auto rowDot = [&](auto curvedTag) {
                    constexpr bool curved = decltype(curvedTag)::value;
                    for (int c = 0; c < N; ++c) {
                        const double hx = rX - (x + c * pix);
                        const double d = std::sqrt(hx * hx + hy2);
                        const double h = mid[c];
                        double horiz = d, vert = H - h;
                        if constexpr (curved) {
                            const double t = d / Re, t2 = t * t;
                            const double sinT = t * (1 - t2 / 6 * (1 - t2 / 20)), cosT = 1 - t2 / 2 * (1 - t2 / 12);
                            horiz = ReH * sinT;
                            vert = ReH * cosT - (Re + h);
                        }
                        const double n = std::sqrt(horiz * horiz + vert * vert);
                        // Computed unconditionally, then selected (no division to skip: vectorisable).
                        const bool above = d < 1e-6;
                        const double dd = above ? 1 : d;
                        const double qx = horiz / n * hx / dd, qy = horiz / n * hy / dd, qz = vert / n;
                        const double ix = above ? 0 : qx, iy = above ? 0 : qy, iz = above ? 1 : qz;
                        o[c] = static_cast<float>((-gxp[c] * ix - gyp[c] * iy + iz) / std::sqrt(gxp[c] * gxp[c] + gyp[c] * gyp[c] + 1));
                    }
                };
                if (earth.curved) rowDot(std::true_type{});
                else rowDot(std::false_type{});
            }
        },
        rowStripes(out.rows));
    return out;
}

/// Horn's gradient along a row of W columns, given the rows above and below it, edge columns
/// clamped (as gdaldem does): hornGradient per column, the interior in a loop without clamps
/// that the compiler vectorises (restrict parameters: the outputs alias nothing).
SARSNAP_VECTOR_CLONES void hornRowKernel(int W, const float* __restrict up, const float* __restrict mid, const float* __restrict dn,
                                         double inv8, double* __restrict gx, double* __restrict gy)
{
    auto at = [&](int cl, int c, int cr) {
        const Gradient g = hornGradient(up, mid, dn, cl, c, cr, inv8, inv8);
        gx[c] = g.dzdx;
        gy[c] = g.dzdy;
    };
    at(0, 0, std::min(1, W - 1));
    for (int c = 1; c < W - 1; ++c) at(c - 1, c, c + 1);
    if (W > 1) at(W - 2, W - 1, W - 1);
}

/// Horn's gradient of row r of `m`, edge rows clamped.
void hornRow(const cv::Mat& m, int r, double inv8, double* gx, double* gy)
{
    const int N = m.rows;
    hornRowKernel(m.cols, m.ptr<float>(std::max(r - 1, 0)), m.ptr<float>(r), m.ptr<float>(std::min(r + 1, N - 1)), inv8, gx, gy);
}

} // namespace

cv::Mat incidenceDot(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth)
{
    const double inv8 = 1.0 / (8 * (g.sideM() / surface.rows));
    return incidenceDotWith(g, surface, p, earth, [&](int r, double* gx, double* gy) { hornRow(surface, r, inv8, gx, gy); });
}

cv::Mat incidenceDot(const PatchGeometry& g, const PlanView& pv, const IncidenceParams& p, const EarthModel& earth)
{
    const cv::Mat surface = pv.elevation + pv.height;
    if (pv.terrainSlope.empty()) return incidenceDot(g, surface, p, earth);
    const double inv8 = 1.0 / (8 * (g.sideM() / surface.rows));
    const cv::Mat& s = pv.terrainSlope;
    const bool features = pv.any3d;
    // The terrain's smooth slope, plus Horn on the feature heights where there are any (the sum
    // in the same order as before: the slope's float, then the features' gradient).
    return incidenceDotWith(g, surface, p, earth, [&](int r, double* gx, double* gy) {
        const int W = s.cols;
        const float* v = s.ptr<float>(r); // (dzdx, dzdy) pairs
        if (!features) {
            for (int c = 0; c < W; ++c) {
                gx[c] = v[2 * c];
                gy[c] = v[2 * c + 1];
            }
            return;
        }
        hornRow(pv.height, r, inv8, gx, gy);
        for (int c = 0; c < W; ++c) {
            gx[c] = v[2 * c] + gx[c];
            gy[c] = v[2 * c + 1] + gy[c];
        }
    });
}

cv::Mat incidenceLayer(const cv::Mat& reflectivity, const cv::Mat& iDotN, const IncidenceParams& ip)
{
    const int rows = reflectivity.rows, cols = reflectivity.cols;
    cv::Mat out(rows, cols, CV_32F);
    const std::vector<double>& tlu = ip.tlu;
    const double k1 = ip.k1, k2 = ip.k2;
    // lookupTlu inlined, operation for operation (the same doubles): the entry and the step to
    // the next, the index by truncation capped at the last interval (a NaN goes there too, as
    // the size_t cast did). Per row three loops: the index and fraction (vectorised), the table
    // reads (a gather, scalar but without branches), Ro (vectorised); checked with
    // -fopt-info-vec (CMakeLists.txt gives this file -fno-trapping-math, which lets the selects
    // vectorise and changes no result).
    const int n = static_cast<int>(tlu.size());
    std::vector<double> base(tlu), diff(tlu.size(), 0.0);
    for (int a = 0; a + 1 < n; ++a)
        diff[static_cast<std::size_t>(a)] = tlu[static_cast<std::size_t>(a) + 1] - tlu[static_cast<std::size_t>(a)];
    const double scale = n >= 2 ? static_cast<double>(n - 1) : 1.0;
    const double last = n >= 2 ? static_cast<double>(n - 2) : 0.0;
    cv::parallel_for_(
        cv::Range(0, rows),
        [&](const cv::Range& rr) SARSNAP_VECTOR_CLONES {
            const int cols = out.cols; // a local: the 32-bit stores below could alias a captured one
            std::vector<std::int32_t> index(static_cast<std::size_t>(cols));
            std::vector<double> frac(static_cast<std::size_t>(cols)), tl(static_cast<std::size_t>(cols));
            std::int32_t* __restrict ai = index.data();
            double* __restrict f = frac.data();
            double* __restrict t = tl.data();
            const double* __restrict b = base.data();
            const double* __restrict d = diff.data();
            for (int r = rr.start; r < rr.end; ++r) {
                const float* __restrict ri = reflectivity.ptr<float>(r);
                const float* __restrict dot = iDotN.ptr<float>(r);
                float* __restrict o = out.ptr<float>(r);
                if (n < 2) {
                    for (int c = 0; c < cols; ++c) {
                        const double v = k2 * dot[c];
                        t[c] = n == 1 ? tlu[0] : std::clamp(v, 0.0, 1.0);
                    }
                } else {
                    for (int c = 0; c < cols; ++c) {
                        const double x = std::clamp(k2 * dot[c], 0.0, 1.0) * scale;
                        const double a = x < last ? static_cast<double>(static_cast<std::int32_t>(x)) : last;
                        ai[c] = static_cast<std::int32_t>(a);
                        f[c] = x - a;
                    }
                    for (int c = 0; c < cols; ++c) t[c] = b[ai[c]] + f[c] * d[ai[c]];
                }
                for (int c = 0; c < cols; ++c) o[c] = static_cast<float>(std::clamp(static_cast<double>(ri[c]) * (k1 + t[c]), 0.0, 255.0));
            }
        },
        rowStripes(out.rows));
    return out;
}

cv::Mat mergeIncidence(const cv::Mat& incidence, const cv::Mat& brightMask, const cv::Mat& shoreMask, const cv::Mat& smoothed,
                       int brightShift, int shoreShift)
{
    const int rows = incidence.rows, cols = incidence.cols;
    cv::Mat out(rows, cols, CV_32F);
    const float brightGain = static_cast<float>(1 << brightShift), shoreGain = static_cast<float>(1 << shoreShift);
    cv::parallel_for_(
        cv::Range(0, rows),
        [&](const cv::Range& rr) SARSNAP_VECTOR_CLONES {
            const int cols = out.cols; // a local: the 32-bit stores below could alias a captured one
            // The masks widened to 32 bits first: selects on 8-bit masks beside 32-bit floats do not
            // vectorise, on 32-bit ones they do.
            std::vector<std::int32_t> wb(static_cast<std::size_t>(cols)), ws(static_cast<std::size_t>(cols));
            std::int32_t* __restrict bmi = wb.data();
            std::int32_t* __restrict smi = ws.data();
            for (int r = rr.start; r < rr.end; ++r) {
                const float* __restrict ro = incidence.ptr<float>(r);
                const std::uint8_t* __restrict bm = brightMask.ptr<std::uint8_t>(r);
                const std::uint8_t* __restrict sm = shoreMask.ptr<std::uint8_t>(r);
                const float* __restrict sh = smoothed.ptr<float>(r);
                float* __restrict o = out.ptr<float>(r);
                for (int c = 0; c < cols; ++c) bmi[c] = bm[c];
                for (int c = 0; c < cols; ++c) smi[c] = sm[c];
                // Selects, not branches; std::min(255, x) as before: x if x < 255, else 255.
                for (int c = 0; c < cols; ++c) {
                    float v = ro[c];
                    const float b = v * brightGain;
                    const float bc = b < 255.0f ? b : 255.0f;
                    v = bmi[c] ? bc : v;
                    const float s = v * shoreGain;
                    const float sc = s < 255.0f ? s : 255.0f;
                    v = smi[c] ? sc : v;
                    o[c] = v * sh[c];
                }
            }
        },
        rowStripes(out.rows));
    return out;
}

IncidenceResult applyIncidence(const PatchGeometry& g, const PlanView& pv, const ShadowResult& shadows, const cv::Mat& iDotN,
                               const IncidenceParams& ip, const BrighteningParams& bp, const FarShoreParams& fp, IncidenceParts* parts,
                               const IncidenceKeys* keys)
{
    // Parameters were checked before any stage ran (sar/RequestValidation.h).
    const int N = g.grid();
    IncidenceParts local;
    IncidenceParts& p = parts ? *parts : local;
    IncidenceResult res;
    res.iDotN = iDotN;
    res.brighteningSkipped = !pv.any3d || !bp.enabled;
    res.farShoreSkipped = farShoreSkips(pv.anyWater, pv.reflectivity, fp);
    // A skipped part is all zeros whatever its parameters: its key leaves them out.
    auto part = [&](std::string& have, std::string want, cv::Mat& m, auto&& make) {
        if (keys && have == want && !m.empty()) return;
        m = make();
        have = keys ? std::move(want) : std::string();
    };
    const IncidenceKeys none;
    const IncidenceKeys& k = keys ? *keys : none;
    part(p.roKey, k.dot + k.incidence, p.ro, [&] { return incidenceLayer(pv.reflectivity, iDotN, ip); });
    part(p.brightKey, k.plan + (res.brighteningSkipped ? std::string("skipped") : k.brightening), p.brightMask,
         [&] { return res.brighteningSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : brighteningMask(pv.height, bp); });
    part(p.shoreKey, k.plan + (res.farShoreSkipped ? std::string("skipped") : k.farShore), p.shoreMask,
         [&] { return res.farShoreSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : farShoreMask(pv.water, pv.reflectivity, fp); });
    res.incidence = p.ro;
    res.brightMask = p.brightMask;
    res.shoreMask = p.shoreMask;
    res.image = mergeIncidence(res.incidence, res.brightMask, res.shoreMask, shadows.smoothed, bp.shift, fp.shift);
    return res;
}

} // namespace sarsnap::core
