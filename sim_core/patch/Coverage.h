#pragma once
// Radar coverage: which ground the ownship's radar sees, out to a radius (the 40-nmi limit by
// default), on a north-up grid of N x N cells centred on the ownship. It runs the snapshot's own
// visibility engine (radialShadows: radial rays from the radar, 4/3-earth curvature, intervening
// terrain; the radio horizon follows from the curvature) over a "patch" the size of the whole
// disc, on the bare terrain (features are below a cell's size at this scale).
#include "base/Geo.h"
#include "base/Progress.h"
#include "patch/PatchGeometry.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>

namespace sarsnap::core {

/// Value of a coverage cell outside the radius (the GeoTIFF's nodata).
inline constexpr std::uint8_t kCoverageOutside = 255;

struct CoverageRequest {
    LatLon ownship;             ///< WGS84 degrees
    double altFt = 15000;       ///< ownship altitude, feet MSL
    double radiusNmi = 40;      ///< 1..40 nmi (the report's range limit)
    int cells = 512;            ///< cells a side, 64..4096 (the grid spans 2 x radius)
    bool curvature = true;      ///< false: flat earth (no radio horizon)
    double kFactor = 4.0 / 3.0; ///< effective earth radius factor (radar refraction)
};

/// Checks the request's fields; throws InputError naming the field, its value and the range.
void validateCoverageRequest(const CoverageRequest& r);

struct Coverage {
    CoverageRequest request;
    /// North-up frame centred on the ownship (AEQD, x east, y north; row 0 north), cells of
    /// sideM / N; the GeoTIFF's CRS and geotransform come from it (output/CoverageWriter.h).
    std::shared_ptr<const PatchGeometry> geometry;
    cv::Mat seen;            ///< CV_8U: 1 seen, 0 hidden, kCoverageOutside beyond the radius
    cv::Mat elevation;       ///< CV_32F, terrain at the cell centres, metres MSL
    double seenFraction = 0; ///< of the cells inside the radius
    double groundUnderOwnshipM = 0;
    double horizonM = 0; ///< radio horizon over sea level, sqrt(2 k R H), metres (0: flat earth)
    int rays = 0;
    double terrainMs = 0, sweepMs = 0, totalMs = 0; ///< wall-clock
    double cpuMs = 0; ///< processor time of the whole process over the run (all threads): less sensitive to a loaded machine
};

/// Computes the coverage. Throws InputError (bad field; ownship below the terrain) or Cancelled.
Coverage computeCoverage(const Scene& scene, const CoverageRequest& request, const Progress* progress = nullptr);

/// Seen/hidden of a WGS84 point from a coverage: 1, 0, or kCoverageOutside (beyond the radius or
/// off the grid).
std::uint8_t coverageAt(const Coverage& c, LatLon p);

} // namespace sarsnap::core
