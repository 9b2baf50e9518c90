#pragma once
// Convolution kernels given as rows x cols values (row-major), as the request JSON holds them:
// the shadow mask's low-pass and the two squint blur kernels.
#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

/// A low-pass kernel (rows x cols, row-major) normalised to unit sum; throws InputError naming
/// `name` for a wrong size, a value that is not finite, or a sum of zero.
cv::Mat normalizedKernel(int rows, int cols, const std::vector<double>& values, const char* name);

/// `kernel` (CV_64F or CV_32F) over `mask` (CV_8U), as cv::filter2D applies it to the mask
/// converted to CV_32F (anchor at the centre, BORDER_REPLICATE), to the bit. filter2D sums
/// kernel value times pixel in the kernel's row-major order, in float, from 0; over a mask of 0
/// and 1 a kernel of one value w sums w once for each 1 under it, so the result is a table of
/// those partial sums indexed by the count of 1s: box sums on bytes, no float image to convert
/// and filter (a third of filter2D's time at 1024). Other kernels (unequal taps, or 50 taps and
/// more, which filter2D filters by DFT), or a mask with other values, go through filter2D itself.
cv::Mat filterMask(const cv::Mat& mask, const cv::Mat& kernel);

} // namespace sarsnap::core
