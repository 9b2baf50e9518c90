#pragma once
// What the visual and IR views need of the plan view's surface, independent of the time of
// day: the unit normal per pixel from Horn's gradient of terrain + feature height (the radar's
// normals, base/Horn.h) in (east, north, up), its orientation class weights for the thermal
// tables, and the per-pixel material slot (the patch's materials, in first-seen order).
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace sarsnap::core {

struct SensorSurface {
    cv::Mat normalE, normalN, normalU;      ///< CV_32F unit normal components
    cv::Mat skyView;                        ///< CV_32F sky view factor (1 + cos slope) / 2
    cv::Mat slot;                           ///< CV_16U material slot
    std::vector<std::string> slotMaterials; ///< scene material name of each slot
    /// Per pixel: four orientation classes and bilinear weights (slope x aspect).
    std::vector<std::array<std::uint8_t, 4>> classes;
    std::vector<std::array<float, 4>> weights;
};

SensorSurface buildSensorSurface(const Scene& scene, const PatchGeometry& g, const PlanView& pv);

} // namespace sarsnap::core
