#include "sar/Noise.h"

#include "base/CpuDispatch.h"
#include "base/Error.h"
#include "base/Random.h"
#include "sar/Stripes.h"
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sarsnap::core {

double rayleighNoise(std::uint64_t seed, int row, int col, double sigma)
{
    std::vector<float> u(static_cast<std::size_t>(col) + 1);
    philoxUniformRow(seed, row, col + 1, u.data()); // (0, 1), counter-based (base/Random.h)
    return sigma * std::sqrt(-2.0 * std::log(static_cast<double>(u[col])));
}

cv::Mat rayleighUnitField(std::uint64_t seed, int rows, int cols)
{
    cv::Mat field(rows, cols, CV_32F);
    // Row by row: uniforms from Philox, ln by OpenCV's vectorised cv::log, then the square root;
    // rows are independent, so the bytes do not depend on how they are shared out.
    cv::parallel_for_(
        cv::Range(0, rows),
        [&](const cv::Range& rr) SARSNAP_VECTOR_CLONES {
            cv::Mat u(1, cols, CV_32F), l(1, cols, CV_32F);
            for (int r = rr.start; r < rr.end; ++r) {
                philoxUniformRow(seed, r, cols, u.ptr<float>());
                cv::log(u, l);
                float* lg = l.ptr<float>();
                for (int c = 0; c < cols; ++c) lg[c] = std::max(0.0f, -2.0f * lg[c]);
                cv::Mat out = field.row(r);
                cv::sqrt(l, out); // OpenCV's vectorised square root (std::sqrt's errno path would not vectorise)
            }
        },
        rowStripes(rows));
    return field;
}

cv::Mat applyNoise(const cv::Mat& image, const cv::Mat& unitField, double sigma, double threshold)
{
    if (!std::isfinite(sigma) || sigma < 0) throw InputError(describe("params", "noise.sigma", "must be >= 0"));
    if (sigma == 0) return image.clone();
    if (unitField.size() != image.size() || unitField.type() != CV_32F)
        throw std::logic_error("applyNoise: the Rayleigh field does not match the image");
    cv::Mat out(image.size(), CV_32F);
    const float s = static_cast<float>(sigma), th = static_cast<float>(threshold);
    const int n = image.cols;
    cv::parallel_for_(
        cv::Range(0, image.rows),
        [&](const cv::Range& rows) SARSNAP_VECTOR_CLONES {
            for (int r = rows.start; r < rows.end; ++r) {
                const float* __restrict in = image.ptr<float>(r);
                const float* __restrict u = unitField.ptr<float>(r);
                float* __restrict o = out.ptr<float>(r);
                for (int c = 0; c < n; ++c) o[c] = in[c] + static_cast<float>(in[c] >= th) * (s * u[c]); // branch-free, vectorised
            }
        },
        rowStripes(image.rows));
    return out;
}

cv::Mat applyNoise(const cv::Mat& image, std::uint64_t seed, double sigma, double threshold)
{
    if (!std::isfinite(sigma) || sigma < 0) throw InputError(describe("params", "noise.sigma", "must be >= 0"));
    if (sigma == 0) return image.clone();
    return applyNoise(image, rayleighUnitField(seed, image.rows, image.cols), sigma, threshold);
}

cv::Mat quantize(const cv::Mat& image)
{
    cv::Mat out;
    image.convertTo(out, CV_8U); // saturate_cast: rounds and clips to 0..255
    return out;
}

} // namespace sarsnap::core
