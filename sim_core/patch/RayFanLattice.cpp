#include "patch/RayFanLattice.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

namespace {

struct Box {
    double x0, y0;
    int ni, nj;
};

/// The rectangle [min(ox, -half), max(ox, half)] x [oy, -half] in cells of `h` (at least one).
Box boxOf(const PatchGeometry& g, double ox, double oy, double h)
{
    const double half = g.sideM() / 2;
    const double x0 = std::min(ox, -half), x1 = std::max(ox, half);
    const double y0 = std::min(oy, -half), y1 = -half;
    return {x0, y0, std::max(1, static_cast<int>(std::ceil((x1 - x0) / h))), std::max(1, static_cast<int>(std::ceil((y1 - y0) / h)))};
}

/// Exact post coordinates at patch-frame points: projections in parallel, then one batched
/// DEM conversion (one lock for a projected DEM). Non-finite where the conversion fails.
void exactPosts(const PatchGeometry& g, const Dem& dem, const std::vector<double>& xs, const std::vector<double>& ys,
                std::vector<double>& col, std::vector<double>& row)
{
    std::vector<LatLon> ll(xs.size());
    cv::parallel_for_(cv::Range(0, static_cast<int>(xs.size())), [&](const cv::Range& r) {
        for (int i = r.start; i < r.end; ++i) ll[i] = g.xyToLatLon(xs[i], ys[i]);
    });
    col.resize(xs.size());
    row.resize(xs.size());
    dem.toPostMany(ll.data(), ll.size(), col.data(), row.data());
}

} // namespace

long RayFanLattice::nodesFor(const PatchGeometry& g, double ox, double oy, double spacingM)
{
    const Box b = boxOf(g, ox, oy, spacingM);
    return static_cast<long>(b.ni + 1) * (b.nj + 1) + static_cast<long>(b.ni) * b.nj; // nodes and cell centres
}

RayFanLattice::RayFanLattice(const PatchGeometry& g, const Dem& dem, double ox, double oy, double spacingM)
{
    const Box b = boxOf(g, ox, oy, spacingM);
    x0_ = b.x0;
    y0_ = b.y0;
    h_ = spacingM;
    ni_ = b.ni;
    nj_ = b.nj;
    // Nodes, then cell centres, in one batch.
    std::vector<double> xs, ys;
    for (int j = 0; j <= nj_; ++j)
        for (int i = 0; i <= ni_; ++i) {
            xs.push_back(x0_ + i * h_);
            ys.push_back(y0_ + j * h_);
        }
    for (int j = 0; j < nj_; ++j)
        for (int i = 0; i < ni_; ++i) {
            xs.push_back(x0_ + (i + 0.5) * h_);
            ys.push_back(y0_ + (j + 0.5) * h_);
        }
    std::vector<double> col, row;
    exactPosts(g, dem, xs, ys, col, row);
    const std::size_t nodes = static_cast<std::size_t>(ni_ + 1) * (nj_ + 1);
    col_.assign(col.begin(), col.begin() + nodes);
    row_.assign(row.begin(), row.begin() + nodes);
    ok_.assign(static_cast<std::size_t>(ni_) * nj_, 0);
    for (int j = 0; j < nj_; ++j)
        for (int i = 0; i < ni_; ++i) {
            const std::size_t c = static_cast<std::size_t>(j) * ni_ + i, e = nodes + c;
            ok_[c] = 1; // for post() below; cleared when the centre disagrees
            double ic = 0, ir = 0;
            const bool inside = post(x0_ + (i + 0.5) * h_, y0_ + (j + 0.5) * h_, ic, ir);
            // NaN anywhere (a failed conversion) fails the comparison, and so the cell.
            ok_[c] = inside && std::abs(ic - col[e]) < kTolerancePosts && std::abs(ir - row[e]) < kTolerancePosts;
            if (!ok_[c]) ++failed_;
        }
}

} // namespace sarsnap::core
