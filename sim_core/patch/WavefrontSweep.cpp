#include "patch/WavefrontSweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace sarsnap::core {

namespace {

/// Linear along a row at column coordinate u (pixel centres at integers), clamped: the bilinear
/// surface on a row's centre line, as the radial sweep samples it.
inline double alongRow(const float* row, int n, double u)
{
    u = std::clamp(u, 0.0, n - 1.0);
    const int i = std::min(static_cast<int>(u), n - 2);
    const double f = u - i;
    return row[i] + f * (row[i + 1] - row[i]);
}

} // namespace

bool wavefrontApplies(const PatchGeometry& g, double /*ox*/, double oy)
{
    return oy < -g.sideM() / 2 - g.pixelSizeM();
}

WavefrontResult wavefrontSweep(const WavefrontInput& in, cv::Mat& mask, ProgressBand& band, long units)
{
    const PatchGeometry& g = *in.geometry;
    const cv::Mat& S = *in.surface;
    const std::vector<double>& entry = *in.entryTangent;
    const int N = g.grid(), rays = static_cast<int>(entry.size());
    const double pix = g.pixelSizeM();
    const double A = in.altM, invTwoRe = in.twoRe > 0 ? 1.0 / in.twoRe : 0.0;
    double x0 = 0, y0 = 0;
    g.pixelToXY(0.5, 0.5, x0, y0); // centre of pixel (0, 0); row r's centre line is y0 - r pix
    const double uo = (in.ox - x0) / pix; // the radar's column coordinate (pixel centres at integers)
    mask.create(N, N, CV_8U);

    // Per ray: its slope in columns per metre of dy, and its distance and inverse distance per
    // metre of dy.
    std::vector<double> slope(rays), lengthPerDy(rays), invLength(rays);
    for (int k = 0; k < rays; ++k) {
        const double a = in.slope0 + k * in.slopeStep;
        slope[k] = a / pix;
        lengthPerDy[k] = std::sqrt(1 + a * a);
        invLength[k] = 1.0 / lengthPerDy[k];
    }
    // Bands of rays fixed by their index, so the threads do not change the result.
    const int bands = std::max(1, std::min(rays / 64, 16));
    std::vector<double> horizon(entry), onRow(rays);
    std::atomic<int> hidden{0};
    std::atomic<long> samples{0};
    const long perRow = std::max(1L, units / (static_cast<long>(bands) * N));
    const double invStep = 1.0 / in.slopeStep;
    cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& range) {
        for (int b = range.start; b < range.end; ++b) {
            const int k0 = static_cast<int>(static_cast<long>(rays) * b / bands);
            const int k1 = static_cast<int>(static_cast<long>(rays) * (b + 1) / bands);
            int myHidden = 0;
            long mySamples = 0;
            double* H = horizon.data();
            double* T = onRow.data();
            int kaPrev = 0, kbPrev = 0; // the rays with a sample in T from the previous row
            for (int r = N - 1; r >= 0; --r) {
                if (!band.advance(perRow)) return;
                const double dy = y0 - r * pix - in.oy; // > 0: the radar is beyond the near edge
                const float* row = S.ptr<float>(r);
                // The rays crossing a line dy inside the patch (clamped to half a pixel beyond).
                auto crossing = [&](double lineDy, int& ka, int& kb) {
                    const double lo = -1.0 - uo, hi = N - uo;
                    ka = k0;
                    kb = k1;
                    while (ka < kb && slope[ka] * lineDy < lo) ++ka;
                    while (kb > ka && slope[kb - 1] * lineDy > hi) --kb;
                };
                int ka = 0, kb = 0;
                if (in.selfShadow) {
                    // Half-way from the previous row (at the near edge: half a pixel before the
                    // first row, clamped to it), joined to the horizon with the previous row's
                    // own sample (T, rays kaPrev..kbPrev; the rays in the patch only narrow).
                    const double dh = dy - pix / 2, invDh = 1.0 / dh, curve = dh * invTwoRe;
                    const float* prev = r == N - 1 ? row : S.ptr<float>(r + 1);
                    crossing(dh, ka, kb);
                    for (int k = ka; k < kb; ++k) {
                        const double u = uo + slope[k] * dh;
                        const double h = 0.5 * (alongRow(prev, N, u) + alongRow(row, N, u));
                        const double t = (A - h) * invDh * invLength[k] + curve * lengthPerDy[k];
                        const double before = k >= kaPrev && k < kbPrev ? std::min(H[k], T[k]) : H[k];
                        H[k] = std::min(before, t);
                    }
                    mySamples += kb - ka;
                }
                // The row's own line: each ray's tangent there judges the pixels nearest to it
                // (the pixel's own point on its ray), and joins the ray's horizon at the next row.
                const double invDy = 1.0 / dy, curve = dy * invTwoRe;
                crossing(dy, ka, kb);
                for (int k = ka; k < kb; ++k)
                    T[k] = (A - alongRow(row, N, uo + slope[k] * dy)) * invDy * invLength[k] + curve * lengthPerDy[k];
                if (in.selfShadow) {
                    kaPrev = ka;
                    kbPrev = kb;
                    mySamples += kb - ka;
                }
                // Ray of column c: nearest in slope, linear in c.
                const double kAt0 = ((x0 - in.ox) * invDy - in.slope0) * invStep, kPerColumn = pix * invDy * invStep;
                // (int) truncates: it differs from floor only on (-1, 0), which the clamp sends to 0 either way.
                auto rayOfColumn = [&](int c) { return std::clamp(static_cast<int>(kAt0 + c * kPerColumn + 0.5), 0, rays - 1); };
                auto firstColumnOf = [&](int k) { // the ray index grows with the column
                    if (k >= rays) return N;
                    int c = std::clamp(static_cast<int>(std::floor((k - 0.5 - kAt0) / kPerColumn)), 0, N);
                    while (c < N && rayOfColumn(c) < k) ++c;
                    while (c > 0 && rayOfColumn(c - 1) >= k) --c;
                    return c;
                };
                std::uint8_t* m = mask.ptr<std::uint8_t>(r);
                const int cEnd = firstColumnOf(k1);
                for (int c = k0 == 0 ? 0 : firstColumnOf(k0); c < cEnd; ++c) {
                    const int k = std::clamp(rayOfColumn(c), ka, kb - 1);
                    const double t = T[k];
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

} // namespace sarsnap::core
