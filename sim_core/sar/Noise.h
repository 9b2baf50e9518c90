#pragma once
// Stage 4b, Rayleigh speckle by radar mode, not added below an intensity threshold (shadow,
// water, roads), and the 8-bit quantisation that ends the simulation. Noise is a pure function
// of (seed, row, column): identical bytes whatever the thread count.
#include <opencv2/core.hpp>
#include <cstdint>

namespace sarsnap::core {

/// Rayleigh variate with scale sigma for a pixel: sigma sqrt(-2 ln u), u in (0, 1) from Philox on
/// (seed, row, col) (base/Random.h), in double precision; applyNoise draws the same u and takes
/// its logarithm in single precision (within 1e-5 relative of this).
double rayleighNoise(std::uint64_t seed, int row, int col, double sigma);

/// Adds noise to pixels at or above the threshold. Returns the noisy image (CV_32F, unclipped,
/// before quantisation) so the noise law can be tested.
cv::Mat applyNoise(const cv::Mat& image, std::uint64_t seed, double sigma, double threshold);
/// The unit-scale Rayleigh field applyNoise draws: sqrt(max(0, -2 ln u)) per pixel (CV_32F,
/// rows x cols), u from Philox on (seed, row, col). It depends on the seed and the size only, so
/// the pipeline keeps it while sigma, threshold or an earlier stage change.
cv::Mat rayleighUnitField(std::uint64_t seed, int rows, int cols);
/// applyNoise on a field from rayleighUnitField(seed, image.rows, image.cols): the same bytes.
cv::Mat applyNoise(const cv::Mat& image, const cv::Mat& unitField, double sigma, double threshold);

/// 8-bit quantisation (round, clip 0..255).
cv::Mat quantize(const cv::Mat& image);

} // namespace sarsnap::core
