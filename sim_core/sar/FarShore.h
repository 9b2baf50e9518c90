#pragma once
// Far-shore enhancement (report section IV): land just behind a water-to-land transition along
// range (water on the radar side) is brightened by 2^shift.
#include "sar/SnapshotParams.h"

#include <opencv2/core.hpp>

namespace sarsnap::core {

/// Water-to-land transitions along range (radar-side water), on the water flag and the
/// pre-shadow reflectivity; the land pixels behind them to enhance.
cv::Mat farShoreMask(const cv::Mat& water, const cv::Mat& reflectivity, const FarShoreParams& p);

/// Whether any pixel counts as water under p.waterSource (else the mask is empty and the stage
/// can be skipped): `anyWaterFlag` for the flag, the darkest pre-shadow reflectivity against
/// the threshold for the report's test.
bool farShoreSeesWater(bool anyWaterFlag, const cv::Mat& reflectivity, const FarShoreParams& p);
/// The stage has nothing to do: switched off, no pixels, or nothing counts as water.
inline bool farShoreSkips(bool anyWaterFlag, const cv::Mat& reflectivity, const FarShoreParams& p)
{
    return !p.enabled || p.pixels <= 0 || !farShoreSeesWater(anyWaterFlag, reflectivity, p);
}

} // namespace sarsnap::core
