#include "ImageEffects.h"

#include "Error.h"
#include "JsonUtil.h"
#include "Resources.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace sarsnap::core {

cv::Mat normalizedKernel(int rows, int cols, const std::vector<double>& k, const char* name)
{
    if (rows < 1 || cols < 1 || static_cast<int>(k.size()) != rows * cols)
        throw InputError(describe("params", name, "needs rows x cols = " + std::to_string(rows * cols) + " values, got " +
                                                      std::to_string(k.size())));
    double sum = 0;
    for (double v : k) {
        if (!std::isfinite(v)) throw InputError(describe("params", name, "holds a value that is not finite"));
        sum += v;
    }
    if (std::abs(sum) < 1e-12) throw InputError(describe("params", name, "sums to zero (a kernel of zeros blacks out the image)"));
    cv::Mat m(rows, cols, CV_64F);
    for (int i = 0; i < rows * cols; ++i) m.at<double>(i / cols, i % cols) = k[i] / sum;
    return m;
}

BlurChoice chooseBlur(double squintDeg, const BlurParams& p)
{
    if (squintDeg < p.narrowBelowDeg) return BlurChoice::Large;
    if (squintDeg <= p.noneAboveDeg) return BlurChoice::Small;
    return BlurChoice::None;
}

const char* blurName(BlurChoice b)
{
    switch (b) {
    case BlurChoice::None: return "none";
    case BlurChoice::Small: return "small";
    case BlurChoice::Large: return "large";
    }
    return "?";
}

cv::Mat applyBlur(const cv::Mat& image, BlurChoice choice, const BlurParams& p)
{
    if (choice == BlurChoice::None) return image.clone();
    const bool large = choice == BlurChoice::Large;
    const int rows = large ? p.largeRows : p.smallRows, cols = large ? p.largeCols : p.smallCols;
    const auto& k = large ? p.largeKernel : p.smallKernel;
    const char* name = large ? "blur.largeKernel" : "blur.smallKernel";
    const cv::Mat kern = normalizedKernel(rows, cols, k, name);
    cv::Mat out;
    cv::filter2D(image, out, CV_32F, kern, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    return out;
}

RadarModeTable RadarModeTable::loadDefault() { return load(resourcePath("radar_modes.json")); }

RadarModeTable RadarModeTable::load(const std::string& path)
{
    RadarModeTable t;
    t.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField root(doc, path);
    const JsonField modes = root["modes"];
    for (auto it = modes.raw().begin(); it != modes.raw().end(); ++it) {
        const JsonField m = modes[it.key()];
        RadarMode rm;
        rm.name = it.key();
        rm.sigma = m["sigma"].num();
        if (rm.sigma < 0) m["sigma"].fail("must be >= 0");
        rm.threshold = m.numOr("threshold", -1.0);
        rm.description = m.strOr("description", "");
        t.modes_[rm.name] = rm;
    }
    t.default_ = root.strOr("defaultMode", t.modes_.empty() ? "" : t.modes_.begin()->first);
    if (!t.modes_.count(t.default_)) root["defaultMode"].fail("unknown mode '" + t.default_ + "'");
    return t;
}

const RadarMode& RadarModeTable::mode(const std::string& name) const
{
    auto it = modes_.find(name);
    if (it == modes_.end()) {
        std::string known;
        for (const auto& [n, m] : modes_) known += (known.empty() ? "" : ", ") + n;
        throw InputError(describe("request", "mode", "unknown radar mode '" + name + "' (known: " + known + ")"));
    }
    return it->second;
}

double rayleighNoise(std::uint64_t seed, int row, int col, double sigma)
{
    std::uint64_t z = seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(row) << 32 | static_cast<std::uint32_t>(col));
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double u = (z >> 11) * (1.0 / 9007199254740992.0); // [0, 1)
    return sigma * std::sqrt(-2.0 * std::log1p(-u));
}

cv::Mat applyNoise(const cv::Mat& image, std::uint64_t seed, double sigma, double threshold)
{
    if (!std::isfinite(sigma) || sigma < 0) throw InputError(describe("params", "noise.sigma", "must be >= 0"));
    cv::Mat out = image.clone();
    if (sigma == 0) return out;
    cv::parallel_for_(cv::Range(0, image.rows), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r)
            for (int c = 0; c < image.cols; ++c) {
                const float v = image.at<float>(r, c);
                if (v >= threshold) out.at<float>(r, c) = static_cast<float>(v + rayleighNoise(seed, r, c, sigma));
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

std::array<std::uint8_t, 256> gainLut(double slope, double intercept)
{
    std::array<std::uint8_t, 256> lut{};
    for (int i = 0; i < 256; ++i) {
        const double v = std::round(slope * (i - intercept));
        lut[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
    return lut;
}

cv::Mat applyGain(const cv::Mat& image8, double slope, double intercept)
{
    if (!std::isfinite(slope) || !std::isfinite(intercept))
        throw InputError(describe("params", "gain", "slope and intercept must be finite"));
    const auto lut = gainLut(slope, intercept);
    cv::Mat table(1, 256, CV_8U, const_cast<std::uint8_t*>(lut.data()));
    cv::Mat out;
    cv::LUT(image8, table, out);
    return out;
}

} // namespace sarsnap::core
