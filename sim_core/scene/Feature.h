#pragma once
// One feature of the scene database, as the report's visual database carried it for SAR: a
// feature code, a surface material (hence a reflectivity index), a SAR height and a SAR-only flag.
#include "base/Geo.h"

#include <array>
#include <string>
#include <vector>

namespace sarsnap::core {

enum class GeometryKind { Polygon, Line, Point };

struct Feature {
    std::string code;     ///< feature code, e.g. "building", "river", a DFAD FID class
    int material = 0;     ///< id in the scene's MaterialTable
    double heightM = 0.0; ///< SAR height above the terrain, metres (0: flat)
    bool sarOnly = false; ///< takes part in SAR only (not in the visual/IR views)
    GeometryKind kind = GeometryKind::Polygon;
    double widthM = 0.0; ///< lines: full width; points: footprint diameter (metres)
    int priority = 0;    ///< where features overlap, the higher priority is drawn on top
    /// Polygon: outer ring then holes; Line: one polyline; Point: one ring of one point.
    /// WGS84; rings are not closed (the last point is not a copy of the first).
    std::vector<std::vector<LatLon>> rings;
    std::array<double, 4> bbox{}; ///< west, south, east, north in degrees
};

/// Recomputes Feature::bbox from the rings.
void updateBounds(Feature& f);

} // namespace sarsnap::core
