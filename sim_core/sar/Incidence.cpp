#include "sar/Incidence.h"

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

/// I.N per pixel with the gradient per pixel from grad(r, c), a callable returning Gradient.
template <typename GradFn>
cv::Mat incidenceDotWith(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth,
                         GradFn&& gradAt)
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
    if (cd > 1e-9) { cx = -g.radarX() / cd; cy = -g.radarY() / cd; }
    const double rX = g.radarX(), rY = g.radarY();
    const double ciX = -cx * std::cos(cel), ciY = -cy * std::cos(cel), ciZ = std::sin(cel);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        // Rows in two passes: the gradients into buffers, then I.N in a loop without calls or
        // branches that the compiler vectorises (checked with -fopt-info-vec); the arithmetic is
        // the per-pixel one, operation for operation, so the values are the same.
        std::vector<double> gx(N), gy(N);
        for (int r = rows.start; r < rows.end; ++r) {
            const float* mid = surface.ptr<float>(r);
            float* o = out.ptr<float>(r);
            for (int c = 0; c < N; ++c) {
                const Gradient grad = gradAt(r, c);
                gx[c] = grad.dzdx;
                gy[c] = grad.dzdy;
            }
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
    }, rowStripes(out.rows));
    return out;
}

/// Horn's gradient of `m` at (r, c), edge rows and columns clamped (as gdaldem does).
inline Gradient hornAt(const cv::Mat& m, int r, int c, double inv8)
{
    const int N = m.rows;
    const float* up = m.ptr<float>(std::max(r - 1, 0));
    const float* mid = m.ptr<float>(r);
    const float* dn = m.ptr<float>(std::min(r + 1, N - 1));
    return hornGradient(up, mid, dn, std::max(c - 1, 0), c, std::min(c + 1, m.cols - 1), inv8, inv8);
}

} // namespace

cv::Mat incidenceDot(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth)
{
    const double inv8 = 1.0 / (8 * (g.sideM() / surface.rows));
    return incidenceDotWith(g, surface, p, earth, [&](int r, int c) { return hornAt(surface, r, c, inv8); });
}

cv::Mat incidenceDot(const PatchGeometry& g, const PlanView& pv, const IncidenceParams& p, const EarthModel& earth)
{
    const cv::Mat surface = pv.elevation + pv.height;
    if (pv.terrainSlope.empty()) return incidenceDot(g, surface, p, earth);
    const double inv8 = 1.0 / (8 * (g.sideM() / surface.rows));
    const cv::Mat& s = pv.terrainSlope;
    if (!pv.any3d)
        return incidenceDotWith(g, surface, p, earth, [&](int r, int c) {
            const cv::Vec2f v = s.at<cv::Vec2f>(r, c);
            return Gradient{v[0], v[1]};
        });
    return incidenceDotWith(g, surface, p, earth, [&](int r, int c) {
        const cv::Vec2f v = s.at<cv::Vec2f>(r, c);
        const Gradient f = hornAt(pv.height, r, c, inv8);
        return Gradient{v[0] + f.dzdx, v[1] + f.dzdy};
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
    for (int a = 0; a + 1 < n; ++a) diff[static_cast<std::size_t>(a)] = tlu[static_cast<std::size_t>(a) + 1] - tlu[static_cast<std::size_t>(a)];
    const double scale = n >= 2 ? static_cast<double>(n - 1) : 1.0;
    const double last = n >= 2 ? static_cast<double>(n - 2) : 0.0;
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& rr) {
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
    }, rowStripes(out.rows));
    return out;
}

cv::Mat mergeIncidence(const cv::Mat& incidence, const cv::Mat& brightMask, const cv::Mat& shoreMask, const cv::Mat& smoothed,
                       int brightShift, int shoreShift)
{
    const int rows = incidence.rows, cols = incidence.cols;
    cv::Mat out(rows, cols, CV_32F);
    const float brightGain = static_cast<float>(1 << brightShift), shoreGain = static_cast<float>(1 << shoreShift);
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& rr) {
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
    }, rowStripes(out.rows));
    return out;
}

IncidenceResult applyIncidence(const PatchGeometry& g, const PlanView& pv, const ShadowResult& shadows, const cv::Mat& iDotN,
                               const IncidenceParams& ip, const BrighteningParams& bp, const FarShoreParams& fp)
{
    // Parameters were checked before any stage ran (sar/RequestValidation.h).
    const int N = g.grid();
    IncidenceResult res;
    res.iDotN = iDotN;
    res.brighteningSkipped = !pv.any3d || !bp.enabled;
    res.farShoreSkipped = farShoreSkips(pv.anyWater, pv.reflectivity, fp);
    res.brightMask = res.brighteningSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : brighteningMask(pv.height, bp);
    res.shoreMask = res.farShoreSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : farShoreMask(pv.water, pv.reflectivity, fp);
    res.incidence = incidenceLayer(pv.reflectivity, iDotN, ip);
    res.image = mergeIncidence(res.incidence, res.brightMask, res.shoreMask, shadows.smoothed, bp.shift, fp.shift);
    return res;
}

} // namespace sarsnap::core
