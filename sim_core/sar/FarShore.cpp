#include "sar/FarShore.h"

#include "base/CpuDispatch.h"
#include "sar/Stripes.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace sarsnap::core {

namespace {

/// The walk in one column band, with the count per column in T (uint8 when `pixels` fits, so
/// the loops run on 16 pixels per vector).
template <typename T>
SARSNAP_VECTOR_CLONES void shoreBand(const cv::Mat& water, const cv::Mat& reflectivity, float wt, std::uint8_t flagBits, int pixels, int c0,
                                     int c1, cv::Mat& mask)
{
    const int N = water.rows, n = c1 - c0;
    std::vector<T> pending(static_cast<std::size_t>(n), 0);
    std::vector<std::uint8_t> wet(static_cast<std::size_t>(n));
    T* __restrict left = pending.data();
    std::uint8_t* __restrict isWater = wet.data();
    const T full = static_cast<T>(pixels);
    for (int r = N - 1; r >= 0; --r) {
        // The report's test on the pre-shadow reflectivity (0..threshold is water), and the
        // water flag: never the shadowed image, whose shadow edges would look like shores.
        const std::uint8_t* __restrict w = water.ptr<std::uint8_t>(r) + c0;
        const float* __restrict f = reflectivity.ptr<float>(r) + c0;
        std::uint8_t* __restrict m = mask.ptr<std::uint8_t>(r) + c0;
        for (int c = 0; c < n; ++c) isWater[c] = static_cast<std::uint8_t>(((w[c] & flagBits) != 0) | (f[c] <= wt));
        for (int c = 0; c < n; ++c) {
            const T l = left[c];
            const std::uint8_t iw = isWater[c];
            m[c] = static_cast<std::uint8_t>((iw ^ 1) & (l > 0));
            const T spent = l > 0 ? static_cast<T>(l - 1) : T(0);
            left[c] = iw ? full : spent;
        }
    }
}

} // namespace

bool farShoreSeesWater(bool anyWaterFlag, const cv::Mat& reflectivity, const FarShoreParams& p)
{
    if (p.waterSource != WaterSource::Reflectivity && anyWaterFlag) return true;
    if (p.waterSource == WaterSource::Flag || reflectivity.empty()) return false;
    double darkest = 0;
    cv::minMaxLoc(reflectivity, &darkest);
    return darkest <= p.waterThreshold + 0.5;
}

cv::Mat farShoreMask(const cv::Mat& water, const cv::Mat& reflectivity, const FarShoreParams& p)
{
    const int N = water.rows;
    cv::Mat mask(N, N, CV_8U, cv::Scalar(0));
    if (!p.enabled || p.pixels <= 0) return mask;
    // One pass down the rows (near range first) with a per-column count of land pixels still to
    // enhance: water arms it, land spends it. The same pixels as walking each column from every
    // water-to-land transition, but row by row through memory. Columns in wide bands (one job
    // per band, not per column: a column alone walks the image with a stride of a whole row),
    // the row loops without branches so the compiler vectorises them (-fopt-info-vec; see
    // CMakeLists.txt); the mask is exact integer logic, so the bytes do not depend on the bands
    // or the thread count.
    // The water source: a threshold below every reflectivity (>= 0) turns the report's test off,
    // a zero mask the flag, so the loop stays one branch-free test.
    const float wt = p.waterSource == WaterSource::Flag ? -1.0f : static_cast<float>(p.waterThreshold) + 0.5f;
    const std::uint8_t flagBits = p.waterSource == WaterSource::Reflectivity ? 0 : 0xff;
    forColumnBands(N, [&](int c0, int c1) {
        if (p.pixels <= 255) shoreBand<std::uint8_t>(water, reflectivity, wt, flagBits, p.pixels, c0, c1, mask);
        else shoreBand<int>(water, reflectivity, wt, flagBits, p.pixels, c0, c1, mask);
    });
    return mask;
}

} // namespace sarsnap::core
