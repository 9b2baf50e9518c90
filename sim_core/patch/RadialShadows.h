#pragma once
// The reference-grade shadow path: radial sweeps from the radar position (not the report's
// parallel columns, which fan apart at short range). Rays leave the radar at an angular spacing
// of one pixel at the patch's far corner; each is traced through the intervening terrain on the
// DEM at sub-post spacing (bilinear) and on through the patch's surface (terrain + features,
// bilinear at half-pixel steps), keeping the running minimum depression tangent. Every pixel is
// answered by its nearest ray at its own distance. With `shadow.sweep` "wavefront" (the default
// preset) the same rays are visited in row order inside the patch where the geometry allows it
// (patch/WavefrontSweep.h: the radar beyond the near edge, or the sun); "radial" (the reference)
// bins every pixel to its ray.
#include "base/Progress.h"
#include "patch/PatchGeometry.h"
#include "patch/PatchParams.h"
#include "patch/Shadows.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

namespace sarsnap::core {

struct OuterFeatures;

struct RadialShadowResult {
    cv::Mat mask; ///< CV_8U, 1 lit, 0 shadow
    int rays = 0;
    double offDemFraction = 0;      ///< of intervening ray length off the DEM
    int hiddenByIntervening = 0;    ///< pixels already below the horizon on entering the patch
    int samples = 0;                ///< intervening samples taken
    int skippedSamples = 0;         ///< intervening samples not needed (rays stopped early)
    int interveningRays = 0;        ///< rays traced over the DEM (one every rayStride of the pixel rays)
    int rayStride = 1;              ///< > 1: intervening horizons traced for one ray in rayStride, linear between
    bool intrapatchSkipped = false; ///< the patch cannot shade itself (see intrapatchCanShadow)
    long intrapatchSamples = 0;     ///< surface samples taken inside the patch
    int raysShadedByOuter = 0;      ///< rays whose entry horizon a feature outside the patch raised
    int fanCells = 0;               ///< cells of the rays' knot lattice (0: knots projected one by one)
    int fanFailedCells = 0;         ///< of them, cells projected exactly (off the lattice's tolerance)
};

/// False when no point of `surface` (CV_32F, metres, the patch grid) can shade another seen from
/// a radar at patch coordinates (ox, oy) and altitude altM: along every ray the surface falls
/// away from the radar more gently than the line of sight, -dh/dd < (A - h) / d - d / twoRe, the
/// condition for the depression tangent never to rise along the ray. Checked per cell of the
/// bilinear surface on the bound of its gradient (conservative: a steep wall, a building, fails
/// it). The radar over the patch: always true.
bool intrapatchCanShadow(const PatchGeometry& g, const cv::Mat& surface, double ox, double oy, double altM, double twoRe);

/// `surface` is the intrapatch terrain + feature height on the patch grid (CV_32F, metres).
/// Cancellable per ray: with `progress`, rays report fromPercent..toPercent and the sweep throws
/// Cancelled soon after a stop is asked for.
struct RadialOptions {
    /// > 0 (coverage maps): pixels farther than this from the radar are not judged (they stay 0),
    /// rays stop there and are spaced one pixel apart at this distance.
    double maxDistanceM = 0;
    /// > 0: step along the rays inside the patch (default: half a pixel or half a post, whichever
    /// is finer); a coverage grid coarser than the DEM steps at half a cell.
    double surfaceStepM = 0;
    /// Feature tops in a frame around the patch (patch/OuterFeatures.h), joined to each ray's
    /// horizon before it enters the patch (nearest frame pixel at half-pixel steps); radar only.
    const OuterFeatures* outer = nullptr;
    /// Sweep inside the patch even where intrapatchCanShadow says nothing can shade (tests).
    bool alwaysSweep = false;
};
RadialShadowResult radialShadows(const Scene& scene, const PatchGeometry& g, const cv::Mat& surface, const ShadowParams& p,
                                 const Progress* progress = nullptr, double fromPercent = 0, double toPercent = 100,
                                 const RadialOptions& options = {});

/// The same engine for any source (Shadows.h's VisibilitySource): radialShadows is it with the
/// radar. For a source at infinity (the sun) the rays are parallel, one pixel apart across the
/// light, each traced back from the patch edge towards the source over the DEM (until no terrain
/// could rise above it) and on through the patch's surface; the earth model of `p` applies.
RadialShadowResult visibilityMask(const Scene& scene, const PatchGeometry& g, const cv::Mat& surface, const VisibilitySource& source,
                                  const ShadowParams& p, const Progress* progress = nullptr, double fromPercent = 0, double toPercent = 100,
                                  const RadialOptions& options = {});

} // namespace sarsnap::core
