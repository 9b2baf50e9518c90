#pragma once
// Per-pixel coordinates of a patch grid without one geodesic projection per pixel: exact values
// on a lattice of nodes every kLatticeStep pixels, bilinear in between. Each lattice cell is
// checked at its centre against the exact value; a cell where interpolation would be off by more
// than the tolerance (near a pole, across a DEM's longitude seam) is computed exactly per pixel.
#include "base/Progress.h"
#include "base/UninitializedVector.h"
#include "patch/PatchGeometry.h"
#include "scene/Dem.h"

#include <array>
#include <vector>

namespace sarsnap::core {

/// Fractional DEM post coordinates and Earth-centred (ECEF, metres) position of every pixel
/// centre of an n x n grid covering the patch (n = grid x supersample).
struct PixelCoordinates {
    int n = 0;
    UninitializedVector<double> demCol, demRow;     ///< post coordinates in the DEM (row-major n x n)
    UninitializedVector<std::array<float, 3>> ecef; ///< ECEF minus the patch centre's ECEF, metres
    int exactCells = 0;                             ///< lattice cells computed exactly per pixel
};

/// With `band`: stops per row of lattice cells once a stop is asked for (throws Cancelled).
/// `toleranceScale` multiplies the interpolation tolerances (0.001 post, 1 cm): a picture of tens
/// of kilometres, such as the out-the-window ground texture, needs no centimetres, and at 1 it would
/// compute almost every pixel exactly (the earth's curvature bends a kilometre cell by a centimetre).
PixelCoordinates pixelCoordinates(const PatchGeometry& geometry, const Dem& dem, int n, ProgressBand* band = nullptr,
                                  double toleranceScale = 1.0);

/// ECEF (metres) of a WGS84 point at height 0.
std::array<double, 3> ecefOf(LatLon p);

} // namespace sarsnap::core
