#pragma once
// Stage 1, the plan view: per pixel terrain elevation (bilinear from the DEM), feature SAR
// height, material, reflectivity index, reflectivity (with the world-anchored SAR texture) and
// the water flag. The modern twin of the AVTS one-frame snapshot (red = reflectivity,
// blue = height).
#include "base/Progress.h"
#include "patch/PatchGeometry.h"
#include "patch/PatchParams.h"
#include "patch/TerrainMesh.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

namespace sarsnap::core {

struct PlanView {
    cv::Mat elevation;    ///< CV_32F, metres MSL
    cv::Mat height;       ///< CV_32F, feature SAR height above the terrain, metres
    cv::Mat material;     ///< CV_16U, material id in the scene's MaterialTable
    cv::Mat reflIndex;    ///< CV_8U, 5-bit reflectivity index
    cv::Mat reflectivity; ///< CV_32F, 8-bit scale (0..255) after texture modulation
    cv::Mat water;        ///< CV_8U, 1 where water (water material or sea rule)
    cv::Mat fallback;     ///< CV_8U, 1 where the elevation rests on fallback (void or off the DEM)
    /// CV_32S, 1 + the index in Scene::features() of the feature drawn at the pixel (the highest
    /// priority whose footprint holds the pixel centre, patch/FeatureRaster.h), 0 where none.
    /// Read-only: its buffer is shared with the plan view's cache of feature layers per grid.
    cv::Mat featureId;
    /// CV_32FC2, the terrain's gradient (rise per metre towards increasing columns, towards
    /// decreasing rows) in the patch frame, from gradients at the DEM posts (central differences,
    /// the tangents of a Catmull-Rom patch) interpolated bilinearly to the pixel: continuous
    /// across post lines, so a smooth hillside has no facets. Empty where pixels are not finer
    /// than posts or the terrain comes from a mesh: incidence then takes Horn's 3 x 3 gradient of
    /// the elevation on the pixel grid (fewer than one post per pixel along both pixel axes at the
    /// patch centre decides, once per patch).
    cv::Mat terrainSlope;
    double fallbackFraction = 0.0; ///< of pixels
    int featuresDrawn = 0;         ///< features intersecting the patch
    int featuresCulled = 0;        ///< features skipped without rasterising (outside the patch)
    int exactLatticeCells = 0;     ///< see PatchSampling.h
    bool anyWater = false;
    bool any3d = false;    ///< any feature height > 0 in the patch
    bool noHeight = false; ///< every feature height in the patch is 0 m (the surface is the terrain)
};

/// The DEM of the scene that holds the patch centre (the first one when none does).
const Dem& demForPatch(const Scene& scene, const PatchGeometry& g);

/// Builds the plan view at the geometry's grid (computed at grid x supersample, area-averaged).
/// With `progress`: cancellable per row (throws Cancelled), reporting fromPercent..toPercent.
PlanView buildPlanView(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, const Progress* progress = nullptr,
                       double fromPercent = 0, double toPercent = 100);

/// Where the plan view's terrain and features come from. The default is the report's
/// "high-density" mode: the full DEM and every feature, SAR-only ones included. The "correlated"
/// mode samples the elevation from the visual database's mesh surface at the pixel centres and
/// draws only the features the visual database holds (not the SAR-only ones).
struct PlanViewSource {
    const TerrainMesh* mesh = nullptr; ///< elevation from this surface instead of the DEM
    bool visualFeaturesOnly = false;   ///< leave out SAR-only features
    double latticeToleranceScale = 1;  ///< pixelCoordinates' toleranceScale (1 for every sensor image)
};

/// As buildPlanView above, from `source`'s terrain and features.
PlanView buildPlanView(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, const PlanViewSource& source,
                       const Progress* progress = nullptr, double fromPercent = 0, double toPercent = 100);

/// World-anchored texture value in [-1, 1] at an ECEF position (metres) for a wavelength.
double textureNoise(double x, double y, double z, double wavelengthM);

} // namespace sarsnap::core
