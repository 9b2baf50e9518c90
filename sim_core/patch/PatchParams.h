#pragma once
// The parameters of what every sensor shares: the plan view and the visibility engine
// (intervening terrain, intrapatch sweeps, earth curvature, shadow smoothing). The SAR's own
// effect parameters are in sar/SnapshotParams.h.
#include "patch/PatchGeometry.h"

#include <vector>

namespace sarsnap::core {

/// How intrapatch sweeps run. Parallel: the report's columns; radial: along rays from the radar;
/// wavefront: the same rays swept over the rows near to far, each pixel from its nearest pixel one
/// row nearer (patch/WavefrontSweep.h; radial where the radar is not beyond the near edge).
enum class SweepKind { Parallel, Radial, Wavefront };
/// "parallel", "radial", "wavefront" (the request JSON's params.shadow.sweep).
inline const char* sweepKindName(SweepKind s)
{
    return s == SweepKind::Radial ? "radial" : s == SweepKind::Wavefront ? "wavefront" : "parallel";
}

struct PlanViewParams {
    int supersample = 1; ///< plan view computed at grid x supersample, then area-averaged
    bool texture = true; ///< SAR-only texture modulation per material (world-anchored)
    /// Terrain normals continuous across post lines where pixels are finer than posts (gradients
    /// at the posts interpolated, PlanView::terrainSlope); false: Horn on the bilinear pixels,
    /// which shows every post cell as a facet (kept to compare).
    bool smoothNormals = true;
};

struct ShadowParams {
    /// Intervening-terrain rays across the patch's near edge; the report used 9. 0 = one ray per
    /// column.
    int rays = 9;
    /// Intrapatch terrain: the report's nearest-post grid of this many samples a side, expanded
    /// by bilinear interpolation (32); 0 = the DEM's full resolution, bilinear at every pixel.
    int intrapatchGrid = 32;
    bool curvature = true;      ///< earth curvature with refraction (false: the report's flat earth)
    double kFactor = 4.0 / 3.0; ///< effective earth radius factor (4/3 for radar)
    /// Distance used in the parallel sweep's tangent: the report's range-only distance Dp
    /// (true) or the true ground distance from the radar to each pixel (false).
    bool reportDistance = true;
    SweepKind sweep = SweepKind::Parallel;
    /// Samples per DEM post spacing along intervening rays (1 = the report's spacing); radial
    /// sweeps also step this much finer than half a pixel inside the patch.
    double raySamplesPerPost = 1.0;
    /// Low-pass kernel applied to the shadow mask before merging (rows x cols, row-major).
    int smoothRows = 3, smoothCols = 3;
    std::vector<double> smoothKernel = std::vector<double>(9, 1.0 / 9.0);
};

/// The earth model a shadow parameter set asks for (flat, or curved with its k-factor).
inline EarthModel earthModelOf(const ShadowParams& p) { return EarthModel{p.curvature, p.kFactor}; }

} // namespace sarsnap::core
