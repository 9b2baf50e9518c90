#pragma once
// Stage 3, incidence (report section IV): Ro = Ri (k1 + TLU(k2 I.N)) with I the unit vector to
// the antenna per pixel and N the surface normal of terrain + features (Horn's 3x3 gradient, as
// gdaldem, or the terrain's continuous gradient from its posts where pixels are finer than posts); vertical-surface brightening at leading edges of feature-height steps; far-shore
// enhancement behind water-to-land transitions; then the smoothed shadow mask is merged.
#include "patch/PatchGeometry.h"
#include "patch/PlanView.h"
#include "patch/Shadows.h"
#include "sar/Brightening.h"
#include "sar/FarShore.h"
#include "sar/SnapshotParams.h"

#include <opencv2/core.hpp>

#include <string>

namespace sarsnap::core {

struct IncidenceResult {
    cv::Mat iDotN;                   ///< CV_32F, I.N per pixel (-1..1)
    cv::Mat incidence;               ///< CV_32F, Ro before brightening and shadow (0..255)
    cv::Mat brightMask;              ///< CV_8U, 1 where vertical-surface brightening applied
    cv::Mat shoreMask;               ///< CV_8U, 1 where far-shore enhancement applied
    cv::Mat image;                   ///< CV_32F, after brightening, far shore and shadow merge (0..255)
    bool brighteningSkipped = false; ///< no 3-D features in the patch
    bool farShoreSkipped = false;    ///< no water in the patch
};

/// I.N per pixel. Normals from z = elevation + height on the pixel grid; I from the pixel to the
/// radar (4/3 earth unless flat), or from the patch centre for every pixel when collimated.
cv::Mat incidenceDot(const PatchGeometry& g, const cv::Mat& surface, const IncidenceParams& p, const EarthModel& earth);

/// I.N per pixel of a plan view, what the pipeline runs: where the plan view carries the
/// terrain's continuous gradient (PlanView::terrainSlope, pixels finer than posts) the normal is
/// that gradient plus Horn's gradient of the feature heights (Horn is linear, so this equals
/// Horn on elevation + height with the terrain's facets removed); elsewhere as above on
/// elevation + height.
cv::Mat incidenceDot(const PatchGeometry& g, const PlanView& pv, const IncidenceParams& p, const EarthModel& earth);

/// TLU lookup: linear between entries equally spaced over [0, 1]; inputs clamped to [0, 1].
double lookupTlu(const std::vector<double>& tlu, double v);

/// Ro = clamp(Ri (k1 + TLU(k2 I.N)), 0, 255) per pixel (CV_32F, 0..255) from the pre-shadow
/// reflectivity and I.N: no shadow, brightening or far shore, so the pipeline caches it apart
/// from them (a far-shore or brightening edit does not recompute it).
cv::Mat incidenceLayer(const cv::Mat& reflectivity, const cv::Mat& iDotN, const IncidenceParams& ip);
/// The final merge: Ro times 2^brightShift where brightMask is set and 2^shoreShift where
/// shoreMask is set (each product capped at 255), times the smoothed shadow mask (CV_32F).
cv::Mat mergeIncidence(const cv::Mat& incidence, const cv::Mat& brightMask, const cv::Mat& shoreMask, const cv::Mat& smoothed,
                       int brightShift, int shoreShift);
/// The parts of the incidence stage a caller keeps between runs (the pipeline): Ro, the
/// brightening mask and the far-shore mask, each with the key of what it was made from.
struct IncidenceParts {
    std::string roKey, brightKey, shoreKey;
    cv::Mat ro, brightMask, shoreMask;
};
/// What each part reads, as keys: I.N (`dot`), the plan view (`plan`) and each part's
/// parameters. A part is made again only when its key changed.
struct IncidenceKeys {
    std::string dot, plan, incidence, brightening, farShore;
};

/// Everything after I.N (computed by incidenceDot on elevation + height, and cached apart by the
/// pipeline: it does not change with the TLU, brightening or far-shore parameters). With `parts`
/// and `keys`, the parts whose inputs are unchanged are reused (a far-shore edit does not
/// recompute Ro); without them every part is computed.
IncidenceResult applyIncidence(const PatchGeometry& g, const PlanView& pv, const ShadowResult& shadows, const cv::Mat& iDotN,
                               const IncidenceParams& ip, const BrighteningParams& bp, const FarShoreParams& fp,
                               IncidenceParts* parts = nullptr, const IncidenceKeys* keys = nullptr);

} // namespace sarsnap::core
