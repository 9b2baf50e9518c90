#pragma once
// The visual database's terrain: a triangle mesh decimated from the DEM around the patch under a
// polygon budget (the AVTS image generator drew 4,000 polygons), shared by the out-the-window view
// and, in the report's "correlated" mode, by the SAR plan view, whose elevation is then sampled
// from this surface ("reverse-transformed from the visual data base such that the resulting
// terrain surface exactly matches the visual (polygonal) terrain surface").
//
// Method: a right-triangulated irregular network (RTIN, Evans, Kirkpatrick and Townsend 2001; the
// error propagation of Agafonkin's "Martini") on a regular grid of 2^k + 1 posts a side sampled
// from the DEM. Every grid post gets the largest vertical error of the longest-edge bisection it
// would add, propagated up the bisection tree, so any error threshold gives a crack-free mesh; the
// polygon budget is met by bisection search on the threshold (the triangle count is monotone in
// it). The error is weighted by distance to the ownship (screen-space error, the patch centre
// weighted 1), so triangles go where the pilot sees detail. Deterministic: no randomness, no
// dependence on thread count.
//
// Frame: the patch frame of PatchGeometry (metres; x cross-range to the right of the line of
// sight, y along it away from the radar, z metres MSL). The grid is axis-aligned in it: post
// (col, row) lies at x = (col - h) s, y = (h - row) s with h = (gridSize - 1) / 2, s = postSpacingM.
#include "base/Progress.h"
#include "patch/PatchGeometry.h"
#include "scene/Scene.h"

#include <array>
#include <cstdint>
#include <vector>

namespace sarsnap::core {

/// The AVTS budget and the largest budget a request may ask for (triangles).
inline constexpr int kAvtsPolygonBudget = 4000;
inline constexpr int kMaxPolygonBudget = 1000000;

struct TerrainMesh {
    int gridSize = 0;          ///< posts a side (2^k + 1)
    double postSpacingM = 0;   ///< grid spacing, metres
    PatchRequest region;       ///< the grid as a patch: same centre and frame, gridSize pixels a side
    std::vector<float> posts;  ///< DEM elevation at every post (row-major, row 0 farthest), metres MSL
    std::vector<float> errors; ///< weighted bisection error per post (RTIN), metres
    float threshold = 0;       ///< posts with errors > threshold are bisection vertices of the mesh

    std::vector<std::array<float, 3>> vertices;          ///< x, y (patch frame) and z (metres MSL)
    std::vector<std::array<std::int32_t, 3>> triangles;  ///< counter-clockwise seen from above (+z)
    std::vector<std::array<std::int32_t, 2>> vertexPost; ///< (col, row) of each vertex

    int budget = 0;                                ///< the polygon budget asked for (triangles)
    double maxErrorM = 0, rmsErrorM = 0;           ///< |mesh - DEM| at every post of the region
    double patchMaxErrorM = 0, patchRmsErrorM = 0; ///< the same over the posts inside the patch
    double patchSideM = 0;                         ///< side of the patch the mesh was built for, metres
    double buildMs = 0;                            ///< time to sample the DEM and build the mesh

    /// Half the side of the square the mesh covers, metres.
    double halfSideM() const { return 0.5 * (gridSize - 1) * postSpacingM; }
    /// The mesh surface at a patch-frame point (metres): barycentric interpolation on the triangle
    /// that holds it (found by descending the bisection tree). Points off the mesh are clamped to it.
    double elevationAt(double xM, double yM) const;
    /// The post grid as a patch geometry (pixel centres = posts).
    PatchGeometry regionGeometry() const;
};

/// Side of the square around the patch that the mesh covers: the ownship, the patch and as much
/// terrain beyond the patch as in front of it (at most 200 km, at least 3 patch sides), metres.
double terrainMeshSideM(const PatchGeometry& g);

/// Builds the mesh for the patch of `g` under `polygonBudget` triangles (2..kMaxPolygonBudget).
/// Cancellable through `progress` (throws Cancelled).
TerrainMesh buildTerrainMesh(const Scene& scene, const PatchGeometry& g, int polygonBudget, const Progress* progress = nullptr);

} // namespace sarsnap::core
