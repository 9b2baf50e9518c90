#pragma once
// The visual plan view: material colours (resources/colours.json) lit by the sun with Lambert
// shading from the radar's own normals (SensorSurface), black in the sun's shadow but for the
// sky (diffuse x sky view factor, plus the light the ground around reflects) and a small night
// floor (starlight and airglow), exposed so that 1000 W/m^2 on a surface shows its table colour.
#include "sensors/SensorSurface.h"
#include "sensors/SensorViews.h"

#include <array>
#include <vector>

namespace sarsnap::core {

inline constexpr double kVisualReferenceWm2 = 1000.0; ///< irradiance that shows a colour as in the table
inline constexpr double kVisualNightFloor = 0.01;     ///< of the reference, always present

/// BGR 8-bit image; `slotColours` the sRGB colour of each material slot.
cv::Mat renderVisual(const SensorSurface& s, const std::vector<std::array<unsigned char, 3>>& slotColours, const cv::Mat& sunLit,
                     const SunState& sun);

} // namespace sarsnap::core
