#pragma once
// The visual and IR plan views of one patch at one time, on exactly the SAR snapshot's grid
// (same geometry and plan view objects), with the sun and the timings that made them.
#include "base/StageTiming.h"
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "sensors/Atmosphere.h"
#include "sensors/Environment.h"
#include "sensors/SolarPosition.h"

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace sarsnap::core {

/// The sun and the air at the snapshot's time, at the patch centre.
struct SunState {
    UtcTime time;
    SolarPosition position;
    SolarIrradiance irradiance;
    double airK = 293.15;
    double skyEmissivity = 0.8;
    double secondsIntoDay = 0; ///< since the local mean solar midnight
};

struct SensorViews {
    std::shared_ptr<const PatchGeometry> geometry;
    std::shared_ptr<const PlanView> planView;
    Environment environment;
    SensorSet sensors;
    SunState sun;
    cv::Mat sunLit;   ///< CV_8U 1 sunlit, 0 in the sun's shadow (terrain and features)
    cv::Mat visual;   ///< CV_8UC3 BGR (OpenCV order), empty unless asked for
    cv::Mat surfaceK; ///< CV_32F surface temperature, kelvin, empty unless IR
    cv::Mat radiance; ///< CV_32F band radiance, W/(m^2 sr), empty unless IR
    std::vector<StageTiming> timings;
    double totalMs = 0;
    double tableBuildMs = 0; ///< of the thermal tables (0 when cached)
    int tableColumns = 0;
    double tableMaxResidualWm2 = 0;
};

} // namespace sarsnap::core
