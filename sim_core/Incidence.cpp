#include "Incidence.h"

#include "Error.h"
#include "Units.h"

#include <algorithm>
#include <cmath>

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

double hornDot(const cv::Mat& surface, int r, int c, double dx, double dy, double ix, double iy, double iz)
{
    const int R = surface.rows, C = surface.cols;
    auto z = [&](int rr, int cc) {
        return static_cast<double>(surface.at<float>(std::clamp(rr, 0, R - 1), std::clamp(cc, 0, C - 1)));
    };
    const double dzdx = ((z(r - 1, c + 1) + 2 * z(r, c + 1) + z(r + 1, c + 1)) - (z(r - 1, c - 1) + 2 * z(r, c - 1) + z(r + 1, c - 1))) /
                        (8 * dx);
    const double dzdy = ((z(r - 1, c - 1) + 2 * z(r - 1, c) + z(r - 1, c + 1)) - (z(r + 1, c - 1) + 2 * z(r + 1, c) + z(r + 1, c + 1))) /
                        (8 * dy);
    return (-dzdx * ix - dzdy * iy + iz) / std::sqrt(dzdx * dzdx + dzdy * dzdy + 1);
}

cv::Mat incidenceDot(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth)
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
    const double inv8 = 1.0 / (8 * pix);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            // Horn's 3x3 neighbourhood with edge rows and columns clamped (as hornDot does).
            const float* up = surface.ptr<float>(std::max(r - 1, 0));
            const float* mid = surface.ptr<float>(r);
            const float* dn = surface.ptr<float>(std::min(r + 1, N - 1));
            float* o = out.ptr<float>(r);
            double x = 0, y = 0;
            g.pixelToXY(r + 0.5, 0.5, x, y);
            const double hy = g.radarY() - y, hy2 = hy * hy;
            for (int c = 0; c < N; ++c) {
                const int cl = std::max(c - 1, 0), cr = std::min(c + 1, N - 1);
                const double dzdx = ((up[cr] + 2.0 * mid[cr] + dn[cr]) - (up[cl] + 2.0 * mid[cl] + dn[cl])) * inv8;
                const double dzdy = ((up[cl] + 2.0 * up[c] + up[cr]) - (dn[cl] + 2.0 * dn[c] + dn[cr])) * inv8;
                double ix, iy, iz;
                if (p.collimated) {
                    // Unit vector towards the radar: opposite of the line of sight, up by the
                    // grazing angle at the centre.
                    ix = -cx * std::cos(cel);
                    iy = -cy * std::cos(cel);
                    iz = std::sin(cel);
                } else {
                    // Direction to the antenna in the pixel's local frame on the effective
                    // sphere: horizontal (Re + H) sin t, vertical (Re + H) cos t - (Re + h), with
                    // t = d / Re (flat earth: d and H - h). No trigonometric call per pixel: t is
                    // below 0.01 rad within 40 nmi, where the series below are exact to 1e-12.
                    const double hx = g.radarX() - (x + c * pix);
                    const double d = std::sqrt(hx * hx + hy2);
                    const double h = mid[c];
                    double horiz = d, vert = H - h;
                    if (earth.curved) {
                        const double t = d / Re, t2 = t * t;
                        const double sinT = t * (1 - t2 / 6 * (1 - t2 / 20)), cosT = 1 - t2 / 2 * (1 - t2 / 12);
                        horiz = (Re + H) * sinT;
                        vert = (Re + H) * cosT - (Re + h);
                    }
                    const double n = std::sqrt(horiz * horiz + vert * vert);
                    ix = d < 1e-6 ? 0 : horiz / n * hx / d;
                    iy = d < 1e-6 ? 0 : horiz / n * hy / d;
                    iz = d < 1e-6 ? 1 : vert / n;
                }
                o[c] = static_cast<float>((-dzdx * ix - dzdy * iy + iz) / std::sqrt(dzdx * dzdx + dzdy * dzdy + 1));
            }
        }
    });
    return out;
}

cv::Mat brighteningMask(const cv::Mat& height, const BrighteningParams& p)
{
    const int N = height.rows;
    cv::Mat mask(N, N, CV_8U, cv::Scalar(0));
    if (!p.enabled || p.pixels <= 0) return mask;
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& cols) {
        for (int c = cols.start; c < cols.end; ++c)
            for (int r = N - 1; r >= 1; --r) {
                // Vertical difference [-1; +1]: height rising from the radar side (row r) to
                // the far side (row r - 1) marks a leading edge facing the radar.
                const float rise = height.at<float>(r - 1, c) - height.at<float>(r, c);
                if (rise < p.stepM) continue;
                for (int k = 0; k < p.pixels && r - 1 - k >= 0; ++k) mask.at<std::uint8_t>(r - 1 - k, c) = 1;
            }
    });
    return mask;
}

cv::Mat farShoreMask(const cv::Mat& water, const cv::Mat& reflectivity, const FarShoreParams& p)
{
    const int N = water.rows;
    cv::Mat mask(N, N, CV_8U, cv::Scalar(0));
    if (!p.enabled || p.pixels <= 0) return mask;
    auto isWater = [&](int r, int c) {
        // The report's test on the pre-shadow reflectivity (0..threshold is water), and the
        // water flag: never the shadowed image, whose shadow edges would look like shores.
        return water.at<std::uint8_t>(r, c) != 0 || reflectivity.at<float>(r, c) <= p.waterThreshold + 0.5f;
    };
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& cols) {
        for (int c = cols.start; c < cols.end; ++c)
            for (int r = N - 1; r >= 1; --r) {
                if (!isWater(r, c) || isWater(r - 1, c)) continue;
                // Water at row r (radar side), land at r - 1: enhance land pixels behind it.
                for (int k = 0; k < p.pixels && r - 1 - k >= 0 && !isWater(r - 1 - k, c); ++k)
                    mask.at<std::uint8_t>(r - 1 - k, c) = 1;
            }
    });
    return mask;
}

IncidenceResult applyIncidence(const PatchGeometry& g, const PlanView& pv, const ShadowResult& shadows, const cv::Mat& iDotN,
                               const IncidenceParams& ip, const BrighteningParams& bp, const FarShoreParams& fp)
{
    for (double v : ip.tlu)
        if (!std::isfinite(v)) throw InputError(describe("params", "incidence.tlu", "holds a value that is not finite"));
    if (!std::isfinite(ip.k1) || !std::isfinite(ip.k2))
        throw InputError(describe("params", "incidence.k1/k2", "must be finite"));
    if (bp.shift < 0 || bp.shift > 8) throw InputError(describe("params", "brightening.shift", "must be 0..8"));
    if (fp.shift < 0 || fp.shift > 8) throw InputError(describe("params", "farShore.shift", "must be 0..8"));
    const int N = g.grid();
    IncidenceResult res;
    res.iDotN = iDotN;
    res.brighteningSkipped = !pv.any3d || !bp.enabled;
    res.farShoreSkipped = !pv.anyWater || !fp.enabled;
    res.brightMask = res.brighteningSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : brighteningMask(pv.height, bp);
    res.shoreMask = res.farShoreSkipped ? cv::Mat(N, N, CV_8U, cv::Scalar(0)) : farShoreMask(pv.water, pv.reflectivity, fp);
    res.incidence.create(N, N, CV_32F);
    res.image.create(N, N, CV_32F);
    const float brightGain = static_cast<float>(1 << bp.shift), shoreGain = static_cast<float>(1 << fp.shift);
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r)
            for (int c = 0; c < N; ++c) {
                const double ri = pv.reflectivity.at<float>(r, c);
                const double ro = std::clamp(ri * (ip.k1 + lookupTlu(ip.tlu, ip.k2 * res.iDotN.at<float>(r, c))), 0.0, 255.0);
                res.incidence.at<float>(r, c) = static_cast<float>(ro);
                float v = static_cast<float>(ro);
                if (res.brightMask.at<std::uint8_t>(r, c)) v = std::min(255.0f, v * brightGain);
                if (res.shoreMask.at<std::uint8_t>(r, c)) v = std::min(255.0f, v * shoreGain);
                res.image.at<float>(r, c) = v * shadows.smoothed.at<float>(r, c);
            }
    });
    return res;
}

} // namespace sarsnap::core
