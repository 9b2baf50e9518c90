#pragma once
// The visual and IR sensors' stages, cached like the SAR's: the surface (normals, orientation
// classes, material slots: per plan view), the thermal tables (per day, place and weather),
// the sun's shadows (per plan view and sun position), then the views themselves. Changing only
// the time of day re-runs the sun's shadows and the two views; the tables stay.
#include "base/Progress.h"
#include "patch/PatchParams.h"
#include "sensors/SensorViews.h"
#include "scene/Scene.h"

#include <memory>

namespace sarsnap::core {

/// The sun's position and the air at `env`'s time at the patch centre.
SunState sunStateFor(const Environment& env, const PatchGeometry& g);

/// The sun's shadows by the radar's own visibility engine (patch/RadialShadows.h) with the
/// source at infinity: terrain and features of the plan view, the DEM beyond the patch towards
/// the sun; straight light rays over the curved earth (k = 1). All zero below the horizon.
cv::Mat sunShadowMask(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const SolarPosition& sun,
                      const ShadowParams& radarShadow, const Progress* progress = nullptr);

class SensorPipeline {
public:
    /// Loads resources/thermal.json and colours.json (InputError naming the file on a problem).
    explicit SensorPipeline(std::shared_ptr<const Scene> scene);
    /// The views `which` asks for (sar is not made here: the SAR pipeline makes it from the same
    /// geometry and plan view). `shadow` gives the ray sampling and earth curvature switch.
    SensorViews run(std::shared_ptr<const PatchGeometry> geometry, std::shared_ptr<const PlanView> planView, const Environment& env,
                    const SensorSet& which, const ShadowParams& shadow, const Progress* progress = nullptr);

private:
    std::shared_ptr<const Scene> scene_;
    struct Cache;
    std::shared_ptr<Cache> cache_;
};

} // namespace sarsnap::core
