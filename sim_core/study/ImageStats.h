#pragma once
// Statistics of snapshot images and of the difference of two, for the A/B comparison and the
// parameter sweep.
//
// API summary. imageStats() of an 8-bit single-channel image: pixel count, mean and standard
// deviation (population, grey levels), the 256-bin histogram, the fraction of pixels at 255
// (saturated) and, when a shadow mask is given (ShadowResult::mask: 1 lit, 0 shadow), the fraction
// in shadow (NaN without one). snapshotStats() does this for a snapshot's displayed image (gain
// applied: what its PNG holds) with its shadow mask. imageDifference() of two single-channel
// images of one size and any depth: RMSE and largest absolute difference in the images' units, and
// the fraction of pixels whose absolute difference exceeds `tolerance` (0: any change).
// differenceImage() renders b - a with a diverging colour map as CV_8UC3 (BGR, OpenCV's order):
// white at 0, red where b is brighter, blue where darker, symmetric around 0 and saturating at
// +-limit (0 = the largest absolute difference, at least 1).
#include "sar/Snapshot.h"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>

namespace sarsnap::core {

struct ImageStats {
    long long pixels = 0;
    double mean = 0.0;                          ///< grey levels
    double stdDev = 0.0;                        ///< population standard deviation, grey levels
    std::array<std::uint64_t, 256> histogram{}; ///< pixel count per grey level
    double saturatedFraction = 0.0;             ///< fraction of pixels at 255
    double shadowFraction = 0.0;                ///< fraction with shadow mask 0; NaN when no mask was given
};

/// Statistics of a CV_8UC1 image; `shadowMask` (CV_8U, 1 lit / 0 shadow, the image's size) is
/// optional. Throws InputError for another type or a mask of another size.
ImageStats imageStats(const cv::Mat& image, const cv::Mat& shadowMask = {});
/// imageStats(s.displayed(), s.shadows->mask).
ImageStats snapshotStats(const Snapshot& s);

struct ImageDifference {
    long long pixels = 0;
    double rmse = 0.0;            ///< sqrt(mean((b - a)^2)), in the images' units
    double maxAbs = 0.0;          ///< max |b - a|
    double changedFraction = 0.0; ///< fraction with |b - a| > tolerance
};

/// The difference b - a of two single-channel images of one size (any depth). Throws InputError
/// for different sizes or channel counts.
ImageDifference imageDifference(const cv::Mat& a, const cv::Mat& b, double tolerance = 0.0);

/// b - a as a diverging colour map, CV_8UC3 BGR: blue (-limit) .. white (0) .. red (+limit);
/// `limit` <= 0 takes max |b - a| (at least 1).
cv::Mat differenceImage(const cv::Mat& a, const cv::Mat& b, double limit = 0.0);
/// The colour (BGR) of one value on that map, for legends: t in -1..1, clamped.
cv::Vec3b divergingColour(double t);

} // namespace sarsnap::core
