#pragma once
// The IR plan view: per pixel the surface temperature from the thermal tables (its material
// slot, its four orientation classes weighted bilinearly, sunlit or in the sun's shadow at this
// time), and the band radiance eps B_band(T) + (1 - eps) eps_sky B_band(T_air) (emission plus
// reflected sky); and the display: white-hot or black-hot, level and gain, or automatic gain.
#include "sensors/BandRadiance.h"
#include "sensors/SensorSurface.h"
#include "sensors/SensorViews.h"
#include "sensors/ThermalTables.h"

#include <vector>

namespace sarsnap::core {

struct IrImage {
    cv::Mat surfaceK; ///< CV_32F kelvin
    cv::Mat radiance; ///< CV_32F W/(m^2 sr)
};

IrImage renderIr(const SensorSurface& s, const ThermalTables& tables, const std::vector<ThermalMaterial>& slotMaterials,
                 const cv::Mat& sunLit, const SunState& sun, const BandRadianceTable& band);

enum class IrPalette { WhiteHot, BlackHot };

/// Level (the value shown mid-grey) and gain (grey levels per unit) that map the 1st..99th
/// percentile of `values` onto 0..255.
void autoLevelGain(const cv::Mat& values, double& level, double& gain);
/// 8-bit display: grey = 127.5 + gain (v - level), clipped, inverted for black-hot.
cv::Mat irDisplay(const cv::Mat& values, IrPalette palette, double level, double gain);

} // namespace sarsnap::core
