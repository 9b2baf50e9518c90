#pragma once
// Stage 2, shadows (report section III): intervening terrain rays from the radar to the patch's
// near edge (minimum depression tangent per ray, interpolated to the columns), then the
// intrapatch front-to-back tangent sweep per column over terrain + feature heights, starting from
// the intervening result. Earth curvature with k-factor refraction, or the report's flat earth.
#include "PatchGeometry.h"
#include "PlanView.h"
#include "Progress.h"
#include "Scene.h"
#include "SnapshotParams.h"

#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

struct InterveningResult {
    std::vector<double> rayTangents;    ///< minimum depression tangent per ray
    std::vector<double> columnTangents; ///< interpolated to the N columns
    double offDemFraction = 0.0;        ///< of ray length off the loaded DEM (fallback elevation)
    int samples = 0;                    ///< terrain samples taken along all rays
};

struct ShadowResult {
    InterveningResult intervening;
    cv::Mat mask;     ///< CV_8U, 1 lit, 0 shadow (before smoothing)
    cv::Mat smoothed; ///< CV_32F 0..1, the mask after the low-pass kernel
    cv::Mat intrapatchTerrain; ///< CV_32F, the terrain the sweep used (32x32 expanded, or full)
    int shadowedPixels = 0;
    int shadowedByIntervening = 0; ///< shadow pixels already hidden at the sweep's start tangent
    bool interveningOccludes = false; ///< false: nothing in the radar's path rises above the rays
};

/// Depression tangent from the radar (altitude altM) to a point at ground distance d and
/// elevation h; with curvature the point drops by d^2 / (2 k R).
inline double depressionTangent(double altM, double h, double d, double twoRe)
{
    return (altM - h + (twoRe > 0 ? d * d / twoRe : 0.0)) / d;
}

/// Terrain along intervening rays without the DEM's lock: the posts under the radar-to-patch fan
/// copied once into a window (single-DEM scenes, windows up to 64 M posts), else the scene's own
/// (locked, multi-DEM) sampling.
class RayTerrain {
public:
    RayTerrain(const Scene& scene, const PatchGeometry& g);
    void sample(const LatLon* points, std::size_t n, ElevationSample* out) const;

private:
    const Scene& scene_;
    const Dem* dem_ = nullptr;
    DemWindow window_;
    bool useWindow_ = false;
};

/// WGS84 points at distances step, 2 step, ..., n step from (x0, y0) along the unit direction
/// (ux, uy) of the patch frame: exact every 32 samples and at the end, linear in between (the
/// projection is smooth over such spans; the error is far below a DEM post).
void rayPoints(const PatchGeometry& g, double x0, double y0, double ux, double uy, double step, int n,
               std::vector<LatLon>& out);

InterveningResult traceIntervening(const Scene& scene, const PatchGeometry& g, const ShadowParams& p,
                                   const Progress* progress = nullptr);

ShadowResult computeShadows(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const ShadowParams& p,
                            const Progress* progress = nullptr);

} // namespace sarsnap::core
