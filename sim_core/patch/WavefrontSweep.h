#pragma once
// The radial sweep visited in row order: the fast path of the visibility engine
// (patch/RadialShadows.h) for its two usual sources, the radar beyond the near edge and the sun.
// The rays are the engine's own (the radar's evenly spaced in slope dx / dy, one pixel apart at
// the far edge; the sun's parallel, one pixel apart across the light). Every ray is straight in
// the patch frame, so where it crosses a row is known in closed form, and the rows are visited
// once, from the source's side: each ray keeps its running minimum tangent (its horizon), takes
// the surface sample half-way from the previous row (bilinear) and the one on the row's centre
// line (linear along the row), the radial sweep's half-pixel steps, and each pixel of the row is
// judged against the horizon of its nearest ray (the engine's assignment) at that ray's point on
// the row. No per-pixel ray bins, no sort, no per-pixel arrays: the state is one tangent per ray,
// and the rows stream through the cache. Like GDAL's viewshed, each pixel is visited once in
// rings from the observer; unlike it, the horizon stays on the ray's own line instead of being
// interpolated between neighbours (which would blur shadow edges sideways). Light closer to the
// rows than to the columns is swept over the transposed patch.
#include "base/Progress.h"
#include "patch/PatchGeometry.h"

#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

struct WavefrontInput {
    const PatchGeometry* geometry = nullptr;
    const cv::Mat* surface = nullptr; ///< CV_32F N x N, terrain + feature height, metres MSL
    double twoRe = 0;                 ///< twice the effective earth radius, metres (0: flat)
    bool selfShadow = true;           ///< false: the patch cannot shade itself, judge against the entry horizon alone
    bool atInfinity = false;
    /// The radar (atInfinity false): patch frame metres, altitude MSL; ray k has slope
    /// dx / dy = rayBase + k rayStep.
    double ox = 0, oy = 0, altM = 0;
    /// The sun (atInfinity true): the unit direction the light travels (patch frame), the tangent
    /// of its elevation, and the light coordinate s0 of the engine's line before the patch; ray k
    /// is the line x (-ly) + y lx = rayBase + k rayStep.
    double lx = 0, ly = 1, tanElevation = 1, s0 = 0;
    double rayBase = 0, rayStep = 1;
    /// Per ray: the minimum tangent of everything before the ray enters the patch (the
    /// intervening terrain, the feature tops just outside); 1e300 for a clear ray.
    const std::vector<double>* entryTangent = nullptr;
};

struct WavefrontResult {
    long samples = 0; ///< surface samples inside the patch
    int hidden = 0;   ///< shadowed pixels already below their ray's entry horizon
};

/// True when the row-order sweep applies: a source at infinity (any direction), or the radar
/// beyond the near edge (more than a pixel before it), so that every ray meets the rows in order.
bool wavefrontApplies(const PatchGeometry& g, bool atInfinity, double oy);

/// Fills `mask` (CV_8U N x N, 1 lit, 0 shadow). Rays are independent, so they are swept in bands
/// fixed by their index on as many threads as there are; the result does not depend on the thread
/// count. Advances `band` by about `units` in all; returns early (mask incomplete) once it reports
/// a stop.
WavefrontResult wavefrontSweep(const WavefrontInput& in, cv::Mat& mask, ProgressBand& band, long units);

} // namespace sarsnap::core
