#pragma once
// One SAR snapshot: its request, geometry, every stage's layers, the 8-bit image and the
// per-stage timings (made by sar/SnapshotPipeline.h).
#include "base/StageTiming.h"
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "patch/Shadows.h"
#include "patch/TerrainMesh.h"
#include "sar/Blur.h"
#include "sar/Incidence.h"
#include "sar/RadarModes.h"
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"

#include <memory>
#include <string>
#include <vector>

namespace sarsnap::core {

struct Snapshot {
    SnapshotRequest request;
    std::shared_ptr<const PatchGeometry> geometry;
    std::shared_ptr<const PlanView> planView;
    std::shared_ptr<const TerrainMesh> mesh; ///< the terrain the plan view sampled, in correlated mode only
    std::shared_ptr<const ShadowResult> shadows;
    std::shared_ptr<const IncidenceResult> incidence;
    BlurChoice blur = BlurChoice::None;
    cv::Mat prenoise;   ///< CV_32F after blur, before noise
    cv::Mat noisy;      ///< CV_32F after noise, before quantisation
    cv::Mat image;      ///< CV_8U, the snapshot before the display gain
    double sigma = 0.0; ///< noise scale used
    double noiseThreshold = 0.0;
    std::vector<StageTiming> timings;
    double totalMs = 0.0;
    double depressionMinDeg = 0.0, depressionMaxDeg = 0.0; ///< over the patch's rows at their terrain

    /// The displayed image: gain applied (never re-simulates).
    cv::Mat displayed() const;
};

} // namespace sarsnap::core
