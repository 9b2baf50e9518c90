#include "sar/Brightening.h"

#include "base/CpuDispatch.h"
#include "sar/Stripes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace sarsnap::core {

namespace {

/// The walk up one column band, the count per column in T (uint8 when `pixels` fits).
template <typename T> SARSNAP_VECTOR_CLONES void brightBand(const cv::Mat& height, float stepF, int pixels, int c0, int c1, cv::Mat& mask)
{
    const int N = height.rows, n = c1 - c0;
    std::vector<T> pending(static_cast<std::size_t>(n), 0);
    std::vector<std::uint8_t> edges(static_cast<std::size_t>(n));
    T* __restrict left = pending.data();
    std::uint8_t* __restrict edge = edges.data();
    const T full = static_cast<T>(pixels);
    for (int q = N - 2; q >= 0; --q) {
        const float* __restrict far = height.ptr<float>(q) + c0;
        const float* __restrict nearer = height.ptr<float>(q + 1) + c0;
        std::uint8_t* __restrict m = mask.ptr<std::uint8_t>(q) + c0;
        for (int c = 0; c < n; ++c) edge[c] = static_cast<std::uint8_t>(!((far[c] - nearer[c]) < stepF));
        for (int c = 0; c < n; ++c) {
            const T l = edge[c] ? full : left[c];
            m[c] = static_cast<std::uint8_t>(l > 0);
            left[c] = l > 0 ? static_cast<T>(l - 1) : T(0);
        }
    }
}

} // namespace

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
    // always was (a NaN rise marks), the float rise against the double step done in float: with
    // stepF the smallest float >= step, rise < step exactly when rise < stepF (no float lies
    // between step and stepF).
    float stepF = static_cast<float>(p.stepM);
    if (static_cast<double>(stepF) < p.stepM) stepF = std::nextafter(stepF, std::numeric_limits<float>::infinity());
    forColumnBands(N, [&](int c0, int c1) {
        if (p.pixels <= 255) brightBand<std::uint8_t>(height, stepF, p.pixels, c0, c1, mask);
        else brightBand<int>(height, stepF, p.pixels, c0, c1, mask);
    });
    return mask;
}

} // namespace sarsnap::core
