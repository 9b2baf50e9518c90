#pragma once
// DEM post coordinates over the fan of intervening rays, from the radar to the patch's near edge,
// without a geodesic projection per ray knot: exact values on a lattice of the patch frame every
// `spacingM` metres, bilinear in between. Each cell is checked at its centre against the exact
// value; a cell off by more than kTolerancePosts (near a pole, across a DEM's longitude seam)
// answers "not here", and the caller projects exactly. The rays of one snapshot cross the same
// few square kilometres hundreds of times (at 40 nmi, 300 rays x 36 knots against 500 nodes).
#include "patch/PatchGeometry.h"
#include "scene/Dem.h"

#include <algorithm>
#include <vector>

namespace sarsnap::core {

class RayFanLattice {
public:
    static constexpr double kTolerancePosts = 1e-3; ///< as the plan view's lattice (PatchSampling.cpp)

    /// Nodes a lattice of the fan from the radar (ox, oy) to the patch's near edge would take.
    static long nodesFor(const PatchGeometry& g, double ox, double oy, double spacingM);
    /// The lattice over the rectangle holding the radar and the near edge (the patch frame's y
    /// runs along the line of sight, so the fan is a thin wedge inside it).
    RayFanLattice(const PatchGeometry& g, const Dem& dem, double ox, double oy, double spacingM);

    /// Post coordinates at patch frame (x, y); false outside the lattice or in a cell that failed
    /// its check (then the caller projects the point exactly).
    bool post(double x, double y, double& col, double& row) const
    {
        const double fi = (x - x0_) / h_, fj = (y - y0_) / h_;
        if (!(fi >= 0 && fj >= 0 && fi <= ni_ && fj <= nj_)) return false;
        const int i = std::min(static_cast<int>(fi), ni_ - 1), j = std::min(static_cast<int>(fj), nj_ - 1);
        const std::size_t cell = static_cast<std::size_t>(j) * ni_ + i;
        if (!ok_[cell]) return false;
        const double fx = fi - i, fy = fj - j;
        const std::size_t n00 = static_cast<std::size_t>(j) * (ni_ + 1) + i, n10 = n00 + ni_ + 1;
        const double w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
        col = w00 * col_[n00] + w01 * col_[n00 + 1] + w10 * col_[n10] + w11 * col_[n10 + 1];
        row = w00 * row_[n00] + w01 * row_[n00 + 1] + w10 * row_[n10] + w11 * row_[n10 + 1];
        return true;
    }
    int cells() const { return ni_ * nj_; }
    int failedCells() const { return failed_; } ///< cells whose points are projected exactly

private:
    double x0_ = 0, y0_ = 0, h_ = 1;
    int ni_ = 1, nj_ = 1;           ///< cells along x and y
    std::vector<double> col_, row_; ///< (nj + 1) x (ni + 1) nodes
    std::vector<char> ok_;          ///< nj x ni cells
    int failed_ = 0;
};

} // namespace sarsnap::core
