#pragma once
// Stage 4, image effects: azimuth blur chosen by squint (report: 1x4 low-pass for squint 15..60
// degrees, 4x8 below 15, none above 60) and Rayleigh noise whose scale comes from the radar mode,
// not added below an intensity threshold (shadow, water, roads). Noise is a pure function of
// (seed, row, column): identical bytes whatever the thread count.
#include "SnapshotParams.h"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sarsnap::core {

/// A low-pass kernel (rows x cols, row-major) normalised to unit sum; throws InputError naming
/// `name` for a wrong size, a value that is not finite, or a sum of zero.
cv::Mat normalizedKernel(int rows, int cols, const std::vector<double>& values, const char* name);

enum class BlurChoice { None, Small, Large };
/// The kernel the squint calls for (squint folded into 0..90 degrees).
BlurChoice chooseBlur(double squintDeg, const BlurParams& p);
const char* blurName(BlurChoice b);

cv::Mat applyBlur(const cv::Mat& image, BlurChoice choice, const BlurParams& p);

struct RadarMode {
    std::string name;
    double sigma = 0.0;      ///< Rayleigh scale parameter, grey levels
    double threshold = -1.0; ///< < 0: use the global default
    std::string description;
};

/// resources/radar_modes.json (or a given file).
class RadarModeTable {
public:
    static RadarModeTable loadDefault();
    static RadarModeTable load(const std::string& path);
    /// Throws InputError naming the mode and listing the known ones.
    const RadarMode& mode(const std::string& name) const;
    const std::map<std::string, RadarMode>& modes() const { return modes_; }
    const std::string& defaultMode() const { return default_; }

private:
    std::map<std::string, RadarMode> modes_;
    std::string default_, path_;
};

/// Rayleigh variate with scale sigma for a pixel: sigma sqrt(-2 ln(1 - u)), u uniform from a hash
/// of (seed, row, col).
double rayleighNoise(std::uint64_t seed, int row, int col, double sigma);

/// Adds noise to pixels at or above the threshold. Returns the noisy image (CV_32F, unclipped,
/// before quantisation) so the noise law can be tested.
cv::Mat applyNoise(const cv::Mat& image, std::uint64_t seed, double sigma, double threshold);

/// 8-bit quantisation (round, clip 0..255).
cv::Mat quantize(const cv::Mat& image);

/// Receiver gain LUT: out = clip(slope (in - intercept), 0, 255) for in = 0..255 (stage 5,
/// display only: never re-simulates).
std::array<std::uint8_t, 256> gainLut(double slope, double intercept);
cv::Mat applyGain(const cv::Mat& image8, double slope, double intercept);

} // namespace sarsnap::core
