#include "sar/FarShore.h"

#include "sar/ColumnBands.h"

#include <algorithm>
#include <vector>

namespace sarsnap::core {

cv::Mat farShoreMask(const cv::Mat& water, const cv::Mat& reflectivity, const FarShoreParams& p)
{
    const int N = water.rows;
    cv::Mat mask(N, N, CV_8U, cv::Scalar(0));
    if (!p.enabled || p.pixels <= 0) return mask;
    // One pass down the rows (near range first) with a per-column count of land pixels still to
    // enhance: water arms it, land spends it. The same pixels as walking each column from every
    // water-to-land transition, but row by row through memory. Columns in wide bands (one job
    // per band, not per column: a column alone walks the image with a stride of a whole row),
    // the row loop without branches so the compiler vectorises it; the mask is exact integer
    // logic, so the bytes do not depend on the bands or the thread count.
    const float wt = static_cast<float>(p.waterThreshold) + 0.5f;
    const int pixels = p.pixels;
    forColumnBands(N, [&](int c0, int c1) {
        std::vector<int> pending(static_cast<std::size_t>(c1 - c0), 0);
        int* __restrict left = pending.data();
        const int n = c1 - c0;
        for (int r = N - 1; r >= 0; --r) {
            // The report's test on the pre-shadow reflectivity (0..threshold is water), and the
            // water flag: never the shadowed image, whose shadow edges would look like shores.
            const std::uint8_t* __restrict w = water.ptr<std::uint8_t>(r) + c0;
            const float* __restrict f = reflectivity.ptr<float>(r) + c0;
            std::uint8_t* __restrict m = mask.ptr<std::uint8_t>(r) + c0;
            for (int c = 0; c < n; ++c) {
                const int isWater = (w[c] != 0) | (f[c] <= wt);
                const int l = left[c];
                m[c] = static_cast<std::uint8_t>(!isWater & (l > 0));
                left[c] = isWater ? pixels : std::max(0, l - 1);
            }
        }
    });
    return mask;
}

} // namespace sarsnap::core
