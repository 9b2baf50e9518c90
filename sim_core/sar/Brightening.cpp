#include "sar/Brightening.h"

#include "sar/ColumnBands.h"

#include <algorithm>
#include <vector>

namespace sarsnap::core {

cv::Mat brighteningMask(const cv::Mat& height, const BrighteningParams& p)
{
    const int N = height.rows;
    cv::Mat mask(N, N, CV_8U, cv::Scalar(0));
    if (!p.enabled || p.pixels <= 0) return mask;
    // A rise of the height from the radar side (row q + 1) to the far side (row q), the vertical
    // difference [-1; +1], marks a leading edge facing the radar: rows q, q - 1, ... q - pixels + 1
    // are brightened. One pass up the image with a per-column count of rows still to mark (an
    // edge sets it to `pixels`), in column bands, branch-free so the compiler vectorises: the
    // same pixels as marking each edge's run column by column. The test is !(rise < step) as it
    // always was (a NaN rise marks).
    const double step = p.stepM;
    const int pixels = p.pixels;
    forColumnBands(N, [&](int c0, int c1) {
        std::vector<int> pending(static_cast<std::size_t>(c1 - c0), 0);
        int* __restrict left = pending.data();
        const int n = c1 - c0;
        for (int q = N - 2; q >= 0; --q) {
            const float* __restrict far = height.ptr<float>(q) + c0;
            const float* __restrict nearer = height.ptr<float>(q + 1) + c0;
            std::uint8_t* __restrict m = mask.ptr<std::uint8_t>(q) + c0;
            for (int c = 0; c < n; ++c) {
                const float rise = far[c] - nearer[c];
                const int l = !(rise < step) ? pixels : left[c];
                m[c] = static_cast<std::uint8_t>(l > 0);
                left[c] = std::max(0, l - 1);
            }
        }
    });
    return mask;
}

} // namespace sarsnap::core
