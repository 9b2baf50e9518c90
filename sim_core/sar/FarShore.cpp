#include "sar/FarShore.h"

#include <algorithm>
#include <vector>

namespace sarsnap::core {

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
    // water-to-land transition, but row by row through memory, the columns of a band together.
    // The water source: a threshold below every reflectivity (>= 0) turns the report's test off,
    // a zero mask the flag, so the loop stays one branch-free test.
    const float wt = p.waterSource == WaterSource::Flag ? -1.0f : static_cast<float>(p.waterThreshold) + 0.5f;
    const std::uint8_t flagBits = p.waterSource == WaterSource::Reflectivity ? 0 : 0xff;
    const int pixels = p.pixels;
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& cols) {
        std::vector<int> pending(static_cast<std::size_t>(cols.end - cols.start), 0);
        for (int r = N - 1; r >= 0; --r) {
            // The report's test on the pre-shadow reflectivity (0..threshold is water), and the
            // water flag: never the shadowed image, whose shadow edges would look like shores.
            const std::uint8_t* w = water.ptr<std::uint8_t>(r);
            const float* f = reflectivity.ptr<float>(r);
            std::uint8_t* m = mask.ptr<std::uint8_t>(r);
            for (int c = cols.start; c < cols.end; ++c) {
                int& left = pending[c - cols.start];
                const bool isWater = (w[c] & flagBits) != 0 || f[c] <= wt;
                m[c] = !isWater && left > 0;
                left = isWater ? pixels : std::max(0, left - 1);
            }
        }
    });
    return mask;
}

} // namespace sarsnap::core
