#pragma once
// The radial sweep visited in row order, near to far: the fast path of the radial engine
// (patch/RadialShadows.h) for the usual geometry, the radar beyond the near edge. The rays are
// the radial sweep's (evenly spaced in slope dx / dy, one pixel apart at the far edge); every ray
// is straight in the patch frame, so where it crosses a row is known in closed form. Each ray
// keeps its running minimum depression tangent (its horizon) while the rows go by: at every row
// it takes the surface sample half-way from the previous row (bilinear) and the one on the row's
// centre line (linear along the row), the radial sweep's half-pixel steps, and each pixel of the
// row is judged against the horizon of its nearest ray (the radial sweep's assignment) at that
// ray's own point on the row. No per-pixel ray bins, no sort, no per-pixel arrays: the state is
// one tangent per ray, and the rows stream through the cache. Like GDAL's viewshed, each pixel is
// visited once in rings from the observer; unlike it, the horizon stays on the ray's own line
// instead of being interpolated between neighbours (which would blur shadow edges sideways).
#include "base/Progress.h"
#include "patch/PatchGeometry.h"

#include <opencv2/core.hpp>

#include <vector>

namespace sarsnap::core {

struct WavefrontInput {
    const PatchGeometry* geometry = nullptr;
    const cv::Mat* surface = nullptr; ///< CV_32F N x N, terrain + feature height, metres MSL
    double ox = 0, oy = 0, altM = 0;  ///< the radar, patch frame metres; altitude MSL, metres
    double twoRe = 0;                 ///< twice the effective earth radius, metres (0: flat)
    bool selfShadow = true;           ///< false: the patch cannot shade itself, judge against the entry horizon alone
    double slope0 = 0, slopeStep = 1; ///< ray k has slope dx / dy = slope0 + k slopeStep
    /// Per ray: the minimum depression tangent of everything before the patch's near edge (the
    /// intervening terrain and the feature tops just outside); 1e300 for a clear ray.
    const std::vector<double>* entryTangent = nullptr;
};

struct WavefrontResult {
    long samples = 0; ///< surface samples inside the patch
    int hidden = 0;   ///< shadowed pixels already below their ray's entry horizon
};

/// True when the row-order sweep applies: the radar beyond the near edge (more than a pixel
/// before it), so every ray enters the patch through the near edge and meets the rows in order.
bool wavefrontApplies(const PatchGeometry& g, double ox, double oy);

/// Fills `mask` (CV_8U N x N, 1 lit, 0 shadow). Rays are independent, so the columns are swept in
/// bands of rays on as many threads as there are; the result does not depend on the thread
/// count. Advances `band` by about `units` in all; returns early (mask incomplete) once it reports
/// a stop.
WavefrontResult wavefrontSweep(const WavefrontInput& in, cv::Mat& mask, ProgressBand& band, long units);

} // namespace sarsnap::core
