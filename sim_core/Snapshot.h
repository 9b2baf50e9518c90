#pragma once
// The snapshot pipeline: plan view -> shadows -> incidence -> image effects (blur, noise), each a
// plain function of immutable inputs; SnapshotPipeline caches every stage's result and re-runs
// only from the first stage whose inputs changed (gain re-runs nothing: it is display-only).
#include "ImageEffects.h"
#include "Incidence.h"
#include "PatchGeometry.h"
#include "PlanView.h"
#include "Progress.h"
#include "Scene.h"
#include "Shadows.h"
#include "SnapshotRequest.h"

#include <memory>
#include <string>
#include <vector>

namespace sarsnap::core {

struct StageTiming {
    std::string stage;
    double ms = 0.0;
    bool skipped = false; ///< nothing to do in this patch (see note)
    bool cached = false;  ///< reused from the previous run (inputs unchanged)
    std::string note;
};

struct Snapshot {
    SnapshotRequest request;
    std::shared_ptr<const PatchGeometry> geometry;
    std::shared_ptr<const PlanView> planView;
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

/// Refuses an ownship below the terrain at its position (message names both heights).
void checkOwnshipAboveTerrain(const Scene& scene, const Ownship& own);

class SnapshotPipeline {
public:
    explicit SnapshotPipeline(std::shared_ptr<const Scene> scene);
    /// Runs the request, reusing cached stages whose inputs are unchanged. Throws InputError for
    /// bad requests (naming the value) and Cancelled when `progress` asks to stop.
    Snapshot run(const SnapshotRequest& request, const Progress* progress = nullptr);
    const Scene& scene() const { return *scene_; }
    std::shared_ptr<const Scene> scenePtr() const { return scene_; }

private:
    std::shared_ptr<const Scene> scene_;
    RadarModeTable modes_;
    struct Cache;
    std::shared_ptr<Cache> cache_;
};

} // namespace sarsnap::core
