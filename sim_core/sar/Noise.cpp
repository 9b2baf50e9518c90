#include "sar/Noise.h"

#include "base/Error.h"
#include "base/Random.h"
#include <cmath>
#include <vector>

namespace sarsnap::core {

double rayleighNoise(std::uint64_t seed, int row, int col, double sigma)
{
    std::vector<float> u(static_cast<std::size_t>(col) + 1);
    philoxUniformRow(seed, row, col + 1, u.data()); // (0, 1), counter-based (base/Random.h)
    return sigma * std::sqrt(-2.0 * std::log(static_cast<double>(u[col])));
}

cv::Mat applyNoise(const cv::Mat& image, std::uint64_t seed, double sigma, double threshold)
{
    if (!std::isfinite(sigma) || sigma < 0) throw InputError(describe("params", "noise.sigma", "must be >= 0"));
    if (sigma == 0) return image.clone();
    cv::Mat out(image.size(), CV_32F);
    const float s = static_cast<float>(sigma), th = static_cast<float>(threshold);
    const int n = image.cols;
    // Row by row: uniforms from Philox, ln by OpenCV's vectorised cv::log, then a branch-free
    // blend; rows are independent, so the bytes do not depend on how they are shared out.
    cv::parallel_for_(cv::Range(0, image.rows), [&](const cv::Range& rows) {
        cv::Mat u(1, n, CV_32F), l(1, n, CV_32F);
        for (int r = rows.start; r < rows.end; ++r) {
            philoxUniformRow(seed, r, n, u.ptr<float>());
            cv::log(u, l);
            float* lg = l.ptr<float>();
            for (int c = 0; c < n; ++c) lg[c] = std::max(0.0f, -2.0f * lg[c]);
            cv::sqrt(l, l); // OpenCV's vectorised square root (std::sqrt's errno path would not vectorise)
            const float* __restrict in = image.ptr<float>(r);
            float* __restrict o = out.ptr<float>(r);
            const float* __restrict lgr = lg;
            for (int c = 0; c < n; ++c) o[c] = in[c] + static_cast<float>(in[c] >= th) * (s * lgr[c]); // branch-free, vectorised
        }
    });
    return out;
}

cv::Mat quantize(const cv::Mat& image)
{
    cv::Mat out;
    image.convertTo(out, CV_8U); // saturate_cast: rounds and clips to 0..255
    return out;
}

} // namespace sarsnap::core
