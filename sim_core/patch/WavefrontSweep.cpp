#include "patch/WavefrontSweep.h"

#include "patch/RayCrossings.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace sarsnap::core {

namespace {

/// Rays from the radar: ray k crosses the line y at column uo + slope_k (y - oy), slope_k in
/// columns per metre; its tangent is the depression tangent at distance (y - oy) L_k
/// (patch/RayCrossings.h has the loops).
struct PointRays {
    const double *slope = nullptr, *length = nullptr, *invLength = nullptr;
    double uo = 0, ox = 0, oy = 0, A = 0, invTwoRe = 0, rayBase = 0, invStep = 1, x0 = 0, pix = 1;
    double dy = 0, invDy = 0, curve = 0; // of the current line
    void line(double y, double shift)
    {
        dy = (y - oy) + shift; // > 0: the radar is beyond the near edge
        invDy = 1.0 / dy;
        curve = dy * invTwoRe;
    }
    double u(int k) const { return uo + slope[k] * dy; }
    /// T[k] for rays ka..kb - 1 on the row line (patch/RayCrossings.h).
    void onRow(int ka, int kb, const float* row, int n, double* T) const { tangentsAlong(crossings(), ka, kb, row, n, T); }
    /// H[k] joined half-way from the previous row, and with T[k] for the rays kaPrev..kbPrev - 1
    /// that have the previous row's own tangent there: three runs, each without a branch.
    void between(int ka, int kb, int kaPrev, int kbPrev, const float* prev, const float* row, int n, const double* T, double* H) const
    {
        const RayLine L = crossings();
        const int j0 = std::clamp(kaPrev, ka, kb), j1 = std::clamp(kbPrev, j0, kb);
        horizonsBetween(L, ka, j0, false, prev, row, n, T, H);
        horizonsBetween(L, j0, j1, true, prev, row, n, T, H);
        horizonsBetween(L, j1, kb, false, prev, row, n, T, H);
    }
    RayLine crossings() const { return {slope, length, invLength, uo, dy, invDy, curve, A}; }
    /// A pixel is judged by its ray's tangent on the row line (the pixel's own point on the ray
    /// to within its lateral offset times the ray's slope, a few hundredths of a pixel): there
    /// is no pixelTangent, unlike ParallelRays.
    static constexpr bool kRowLineJudges = true;
    /// The ray of column c on this line is the nearest of kAt0 + c kPerColumn.
    void pixelRays(double& kAt0, double& kPerColumn) const
    {
        kAt0 = ((x0 - ox) * invDy - rayBase) * invStep;
        kPerColumn = pix * invDy * invStep;
    }
};

/// Parallel rays (the sun): ray k is the line x wx + y wy = rayBase + k rayStep; its tangent is
/// minus the point's height above the light rays (Shadows.h, sunTangent).
struct ParallelRays {
    double wx = 1, wy = 0, lx = 0, ly = 1, s0 = 0, tanE = 1, invTwoRe = 0, rayBase = 0, rayStep = 1, x0 = 0, pix = 1;
    double y = 0, uA = 0, uK = 0; // of the current line
    void line(double yy, double shift)
    {
        y = yy + shift;
        uA = ((rayBase - y * wy) / wx - x0) / pix;
        uK = rayStep / (wx * pix);
    }
    double u(int k) const { return uA + k * uK; }
    double tangent(int /*k*/, double u, double h) const
    {
        const double px = x0 + u * pix;
        const double s = px * lx + y * ly - s0;
        return -(h - (px * px + y * y) * invTwoRe + s * tanE);
    }
    void onRow(int ka, int kb, const float* row, int n, double* T) const
    {
        for (int k = ka; k < kb; ++k) {
            const double uk = u(k);
            T[k] = tangent(k, uk, heightAlong(row, n, uk));
        }
    }
    void between(int ka, int kb, int kaPrev, int kbPrev, const float* prev, const float* row, int n, const double* T, double* H) const
    {
        for (int k = ka; k < kb; ++k) {
            const double uk = u(k);
            const double t = tangent(k, uk, heightBetween(prev, row, n, uk));
            const double before = k >= kaPrev && k < kbPrev ? std::min(H[k], T[k]) : H[k];
            H[k] = std::min(before, t);
        }
    }
    void pixelRays(double& kAt0, double& kPerColumn) const
    {
        kAt0 = (x0 * wx + y * wy - rayBase) / rayStep;
        kPerColumn = pix * wx / rayStep;
    }
    /// A pixel's tangent at the foot of its centre on its ray k (bilinear there), as the radial
    /// bins judge it: a light oblique to the columns crosses the row line up to 0.7 pixel from the
    /// centre, which would move shadow ends along the light by up to half a pixel.
    static constexpr bool kRowLineJudges = false;
    double pixelTangent(int k, int r, int c, const cv::Mat& S) const
    {
        const double px = x0 + c * pix, py = y0 - r * pix;
        const double off = px * wx + py * wy - (rayBase + k * rayStep); // (wx, wy) is the rays' unit normal
        const double fx = px - off * wx, fy = py - off * wy;
        const double cc = std::clamp((fx - x0) * invPix, 0.0, S.cols - 1.0), rr = std::clamp((y0 - fy) * invPix, 0.0, S.rows - 1.0);
        const int c0 = std::min(static_cast<int>(cc), S.cols - 2), r0 = std::min(static_cast<int>(rr), S.rows - 2);
        const double ax = cc - c0, ay = rr - r0;
        const float* a = S.ptr<float>(r0);
        const float* b = S.ptr<float>(r0 + 1);
        const double h = (1 - ay) * ((1 - ax) * a[c0] + ax * a[c0 + 1]) + ay * ((1 - ax) * b[c0] + ax * b[c0 + 1]);
        const double s = fx * lx + fy * ly - s0;
        return -(h - (fx * fx + fy * fy) * invTwoRe + s * tanE);
    }
    double y0 = 0, invPix = 1; ///< centre line of row 0; 1 / pix
};

/// The sweep over the rows of S (N x N; row r's centre line at y0 - r pix), from the last row up
/// (towards +y) or from the first down. The ray family knows where pixel (0, 0) is.
template <typename Rays>
WavefrontResult sweepRows(const Rays& family, const cv::Mat& S, double y0, double pix, bool upwards, bool selfShadow,
                          const std::vector<double>& entry, cv::Mat& mask, ProgressBand& band, long units)
{
    const int N = S.rows, rays = static_cast<int>(entry.size());
    mask.create(N, N, CV_8U);
    // Bands of rays fixed by their index, so the threads do not change the result.
    const int bands = std::max(1, std::min(rays / 64, 4));
    std::vector<double> horizon(entry), onRow(rays);
    std::atomic<int> hidden{0};
    std::atomic<long> samples{0};
    const long perRow = std::max(1L, units / (static_cast<long>(bands) * N));
    const double towards = upwards ? 1.0 : -1.0; // the light's direction in y
    cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& range) {
        for (int b = range.start; b < range.end; ++b) {
            const int k0 = static_cast<int>(static_cast<long>(rays) * b / bands);
            const int k1 = static_cast<int>(static_cast<long>(rays) * (b + 1) / bands);
            Rays f = family;
            int myHidden = 0;
            long mySamples = 0;
            double* H = horizon.data();
            double* T = onRow.data();
            int kaPrev = 0, kbPrev = 0; // the rays with a sample in T from the previous row
            // The rays of this band crossing the current line inside the patch (half a pixel
            // beyond its edges, clamped): an interval, u being linear in k.
            auto crossing = [&](int& ka, int& kb) {
                ka = k0;
                kb = k1;
                auto out = [&](int k) {
                    const double u = f.u(k);
                    return u < -1.0 || u > N;
                };
                while (ka < kb && out(ka)) ++ka;
                while (kb > ka && out(kb - 1)) --kb;
            };
            for (int step = 0; step < N; ++step) {
                if (!band.advance(perRow)) return;
                const int r = upwards ? N - 1 - step : step;
                const double y = y0 - r * pix;
                const float* row = S.ptr<float>(r);
                int ka = 0, kb = 0;
                if (selfShadow) {
                    // Half-way from the previous row (on the first: half a pixel before it, clamped
                    // to it), joined to the horizon with the previous row's own sample.
                    const float* prev = step == 0 ? row : S.ptr<float>(upwards ? r + 1 : r - 1);
                    f.line(y, -towards * pix / 2);
                    crossing(ka, kb);
                    f.between(ka, kb, kaPrev, kbPrev, prev, row, N, T, H);
                    mySamples += kb - ka;
                }
                // The row's own line: each ray's tangent there judges the pixels nearest to it
                // (the pixel's own point on its ray), and joins the ray's horizon at the next row.
                f.line(y, 0.0);
                crossing(ka, kb);
                f.onRow(ka, kb, row, N, T);
                if (ka < kb && step + 1 < N) {
                    // The next row under this band's rays, fetched while this one is judged: the
                    // rows are a page apart, where the hardware's prefetch stops.
                    const int rn = upwards ? r - 1 : r + 1;
                    const double ua = f.u(ka), ub = f.u(kb - 1);
                    const int c0 = std::clamp(static_cast<int>(std::min(ua, ub)) - 2, 0, N - 1);
                    const int c1 = std::clamp(static_cast<int>(std::max(ua, ub)) + 3, 0, N - 1);
                    const float* next = S.ptr<float>(rn);
                    for (int c = c0; c <= c1; c += 16) __builtin_prefetch(next + c);
                    __builtin_prefetch(next + c1);
                }
                if (selfShadow) {
                    kaPrev = ka;
                    kbPrev = kb;
                    mySamples += kb - ka;
                }
                if (ka >= kb) continue; // no ray of this band in the patch here, so none of its pixels
                double kAt0 = 0, kPerColumn = 0;
                f.pixelRays(kAt0, kPerColumn);
                auto rayOf = [&](int c) { return rayOfColumn(c, kAt0, kPerColumn, rays - 1); };
                // The columns whose ray is in k0..k1 - 1 (with the clamped ones at the ends).
                const double ca = (k0 - 0.5 - kAt0) / kPerColumn, cb = (k1 - 0.5 - kAt0) / kPerColumn;
                int lo = static_cast<int>(std::floor(std::min(ca, cb))) - 1, hi = static_cast<int>(std::ceil(std::max(ca, cb))) + 2;
                if (k0 == 0) (kPerColumn > 0 ? lo : hi) = kPerColumn > 0 ? 0 : N;
                if (k1 == rays) (kPerColumn > 0 ? hi : lo) = kPerColumn > 0 ? N : 0;
                lo = std::clamp(lo, 0, N);
                hi = std::clamp(hi, 0, N);
                // rayOf is monotonic in c, so the columns of this band are one interval:
                // trim the ends, and the loop has no branch (the compiler vectorises it).
                auto outside = [&](int c) {
                    const int kc = rayOf(c);
                    return kc < k0 || kc >= k1;
                };
                while (lo < hi && outside(lo)) ++lo;
                while (hi > lo && outside(hi - 1)) --hi;
                std::uint8_t* m = mask.ptr<std::uint8_t>(r);
                if constexpr (Rays::kRowLineJudges)
                    myHidden += judgeColumns(lo, hi, kAt0, kPerColumn, rays - 1, ka, kb - 1, T, H, entry.data(), m);
                else
                    for (int c = lo; c < hi; ++c) {
                        const int k = std::clamp(rayOf(c), ka, kb - 1);
                        const double t = f.pixelTangent(k, r, c, S);
                        const bool lit = t <= H[k] + 1e-12;
                        m[c] = lit ? 1 : 0;
                        if (!lit && t > entry[k]) ++myHidden;
                    }
            }
            hidden += myHidden;
            samples += mySamples;
        }
    });
    return {samples.load(), hidden.load()};
}

} // namespace

bool wavefrontApplies(const PatchGeometry& g, bool atInfinity, double oy) { return atInfinity || oy < -g.sideM() / 2 - g.pixelSizeM(); }

WavefrontResult wavefrontSweep(const WavefrontInput& in, cv::Mat& mask, ProgressBand& band, long units)
{
    const PatchGeometry& g = *in.geometry;
    const std::vector<double>& entry = *in.entryTangent;
    const int rays = static_cast<int>(entry.size());
    const double pix = g.pixelSizeM();
    const double invTwoRe = in.twoRe > 0 ? 1.0 / in.twoRe : 0.0;
    double x0 = 0, y0 = 0;
    g.pixelToXY(0.5, 0.5, x0, y0); // centre of pixel (0, 0); row r's centre line is y0 - r pix
    if (!in.atInfinity) {
        // Per ray: its slope in columns per metre of dy, and its distance and inverse distance
        // per metre of dy.
        std::vector<double> slope(rays), length(rays), invLength(rays);
        for (int k = 0; k < rays; ++k) {
            const double a = in.rayBase + k * in.rayStep;
            slope[k] = a / pix;
            length[k] = std::sqrt(1 + a * a);
            invLength[k] = 1.0 / length[k];
        }
        PointRays f;
        f.slope = slope.data();
        f.length = length.data();
        f.invLength = invLength.data();
        f.uo = (in.ox - x0) / pix;
        f.ox = in.ox;
        f.oy = in.oy;
        f.A = in.altM;
        f.invTwoRe = invTwoRe;
        f.rayBase = in.rayBase;
        f.invStep = 1.0 / in.rayStep;
        f.x0 = x0;
        f.pix = pix;
        return sweepRows(f, *in.surface, y0, pix, true, in.selfShadow, entry, mask, band, units);
    }
    // The sun: rows in the light's direction, over the transposed patch when the light runs
    // closer to the rows than to the columns. Transposed, a point (x, y) is at (-y, -x) (the
    // square is centred, so pixel (r, c) of the transpose has the same centre coordinates as
    // pixel (r, c) of the patch): the light (lx, ly) becomes (-ly, -lx) and the rays' lines
    // x (-ly) + y lx = w become x (-lx) + y ly = w.
    ParallelRays f;
    const bool transpose = std::abs(in.lx) > std::abs(in.ly);
    f.lx = transpose ? -in.ly : in.lx;
    f.ly = transpose ? -in.lx : in.ly;
    f.wx = transpose ? -in.lx : -in.ly;
    f.wy = transpose ? in.ly : in.lx;
    f.s0 = in.s0;
    f.tanE = in.tanElevation;
    f.invTwoRe = invTwoRe;
    f.rayBase = in.rayBase;
    f.rayStep = in.rayStep;
    f.x0 = x0;
    f.y0 = y0;
    f.pix = pix;
    f.invPix = 1.0 / pix;
    if (!transpose) return sweepRows(f, *in.surface, y0, pix, f.ly > 0, in.selfShadow, entry, mask, band, units);
    cv::Mat surfaceT, maskT;
    cv::transpose(*in.surface, surfaceT);
    const WavefrontResult out = sweepRows(f, surfaceT, y0, pix, f.ly > 0, in.selfShadow, entry, maskT, band, units);
    if (!band.stopped()) cv::transpose(maskT, mask);
    return out;
}

} // namespace sarsnap::core
