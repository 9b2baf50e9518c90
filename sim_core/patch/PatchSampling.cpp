#include "patch/PatchSampling.h"

#include "base/CpuDispatch.h"
#include "base/ReleaseOnUnwind.h"

#include <GeographicLib/Geocentric.hpp>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace sarsnap::core {

namespace {
constexpr int kLatticeStep = 16;
constexpr double kTolerancePosts = 1e-3; // interpolation error allowed in DEM post coordinates
constexpr double kToleranceEcefM = 1e-2; // and in position, metres

struct Node {
    double col, row;
    std::array<double, 3> ecef;
};

/// Exact nodes for a list of fractional pixel positions (in the n-grid): projections in
/// parallel, then one batched DEM coordinate conversion. With `band`: asks every 1024 nodes
/// whether to stop (the lattice of a 4096 grid is 130,000 geodesic projections before the first
/// row, too long for a cancel to wait for) and throws Cancelled after the loop.
std::vector<Node> exactNodes(const PatchGeometry& g, const Dem& dem, const std::vector<std::pair<double, double>>& rc, double scale,
                             const std::array<double, 3>& origin, ProgressBand* band = nullptr)
{
    std::vector<LatLon> ll(rc.size());
    std::vector<Node> out(rc.size());
    cv::parallel_for_(cv::Range(0, static_cast<int>(rc.size())), [&](const cv::Range& r) {
        for (int i = r.start; i < r.end; ++i) {
            if (band && ((i - r.start) & 1023) == 0 && !band->poll()) return;
            ll[i] = g.pixelToLatLon(rc[i].first * scale, rc[i].second * scale);
            const auto e = ecefOf(ll[i]);
            for (int k = 0; k < 3; ++k) out[i].ecef[k] = e[k] - origin[k];
        }
    });
    if (band && band->stopped()) throw Cancelled();
    std::vector<double> col(rc.size()), row(rc.size());
    dem.toPostMany(ll.data(), ll.size(), col.data(), row.data());
    for (std::size_t i = 0; i < rc.size(); ++i) {
        out[i].col = col[i];
        out[i].row = row[i];
    }
    return out;
}

/// One row of a lattice cell's pixels, bilinear between its corner nodes: interpAt in
/// pixelCoordinates operation for operation (the same values), in a loop the compiler
/// vectorises (restrict parameters: the outputs do not overlap).
SARSNAP_VECTOR_CLONES void interpolateRow(int count, const double* __restrict fxs, double fy, const Node& n00, const Node& n01,
                                          const Node& n10, const Node& n11, double* __restrict col, double* __restrict row,
                                          std::array<float, 3>* __restrict ecef)
{
    const Node a = n00, b = n01, c = n10, d = n11; // locals: the stores cannot alias them
    for (int k = 0; k < count; ++k) {
        const double fx = fxs[k];
        const double w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
        col[k] = w00 * a.col + w01 * b.col + w10 * c.col + w11 * d.col;
        row[k] = w00 * a.row + w01 * b.row + w10 * c.row + w11 * d.row;
        for (int e = 0; e < 3; ++e) ecef[k][e] = static_cast<float>(w00 * a.ecef[e] + w01 * b.ecef[e] + w10 * c.ecef[e] + w11 * d.ecef[e]);
    }
}

Node exactNode(const PatchGeometry& g, const Dem& dem, double row, double col, double scale, const std::array<double, 3>& origin)
{
    return exactNodes(g, dem, {{row, col}}, scale, origin).front();
}
} // namespace

std::array<double, 3> ecefOf(LatLon p)
{
    std::array<double, 3> e{};
    GeographicLib::Geocentric::WGS84().Forward(p.latDeg, p.lonDeg, 0.0, e[0], e[1], e[2]);
    return e;
}

PixelCoordinates pixelCoordinates(const PatchGeometry& g, const Dem& dem, int n, ProgressBand* band, double toleranceScale)
{
    const double tolPosts = kTolerancePosts * toleranceScale, tolEcefM = kToleranceEcefM * toleranceScale;
    PixelCoordinates pc;
    pc.n = n;
    const std::size_t total = static_cast<std::size_t>(n) * n;
    // Not zero-filled (base/UninitializedVector.h): every element is written below, and the
    // pages are first touched there, by the threads that fill them, with a cancel check per row
    // of lattice cells (zero-filling the 470 MB of a 4096 grid here took 4 s on a fresh heap with
    // the cores loaded, 27 s under TSan, and a cancel waited for it).
    pc.demCol.resize(total);
    pc.demRow.resize(total);
    pc.ecef.resize(total);
    const ReleaseOnUnwind release(pc);                      // a cancel frees it off this thread (base/ReleaseOnUnwind.h)
    const double scale = static_cast<double>(g.grid()) / n; // fine pixel -> geometry pixel
    const auto origin = ecefOf(g.request().center);
    const int cells = (n + kLatticeStep - 1) / kLatticeStep;
    // Nodes at pixel centres 0, step, 2 step, ..., and the last pixel centre.
    std::vector<double> nodePos(cells + 1);
    for (int k = 0; k <= cells; ++k) nodePos[k] = std::min(k * kLatticeStep, n - 1) + 0.5;
    std::vector<std::pair<double, double>> at;
    for (int a = 0; a <= cells; ++a)
        for (int b = 0; b <= cells; ++b) at.emplace_back(nodePos[a], nodePos[b]);
    const std::vector<Node> nodes = exactNodes(g, dem, at, scale, origin, band);
    // Each cell is checked at its centre against the exact value.
    at.clear();
    for (int a = 0; a < cells; ++a)
        for (int b = 0; b < cells; ++b) at.emplace_back((nodePos[a] + nodePos[a + 1]) / 2, (nodePos[b] + nodePos[b + 1]) / 2);
    const std::vector<Node> centres = exactNodes(g, dem, at, scale, origin, band);
    int exact = 0;
    std::mutex m;
    cv::parallel_for_(cv::Range(0, cells), [&](const cv::Range& range) {
        int localExact = 0;
        for (int a = range.start; a < range.end; ++a) {
            if (band && !band->poll()) break; // cancelled: thrown below, outside the loop
            for (int b = 0; b < cells; ++b) {
                const Node& n00 = nodes[static_cast<std::size_t>(a) * (cells + 1) + b];
                const Node& n01 = nodes[static_cast<std::size_t>(a) * (cells + 1) + b + 1];
                const Node& n10 = nodes[static_cast<std::size_t>(a + 1) * (cells + 1) + b];
                const Node& n11 = nodes[static_cast<std::size_t>(a + 1) * (cells + 1) + b + 1];
                const double r0 = nodePos[a], r1 = nodePos[a + 1], c0 = nodePos[b], c1 = nodePos[b + 1];
                auto fractionY = [&](double r) { return r1 > r0 ? (r - r0) / (r1 - r0) : 0; };
                auto fractionX = [&](double c) { return c1 > c0 ? (c - c0) / (c1 - c0) : 0; };
                auto interpAt = [&](double fy, double fx) {
                    const double w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
                    Node o{};
                    o.col = w00 * n00.col + w01 * n01.col + w10 * n10.col + w11 * n11.col;
                    o.row = w00 * n00.row + w01 * n01.row + w10 * n10.row + w11 * n11.row;
                    for (int k = 0; k < 3; ++k) o.ecef[k] = w00 * n00.ecef[k] + w01 * n01.ecef[k] + w10 * n10.ecef[k] + w11 * n11.ecef[k];
                    return o;
                };
                const double rm = (r0 + r1) / 2, cm = (c0 + c1) / 2;
                const Node& e = centres[static_cast<std::size_t>(a) * cells + b];
                const Node i = interpAt(fractionY(rm), fractionX(cm));
                const bool ok =
                    std::abs(e.col - i.col) < tolPosts && std::abs(e.row - i.row) < tolPosts &&
                    std::abs(e.ecef[0] - i.ecef[0]) + std::abs(e.ecef[1] - i.ecef[1]) + std::abs(e.ecef[2] - i.ecef[2]) < tolEcefM;
                if (!ok) ++localExact;
                const int ra = a * kLatticeStep, rb = std::min(n, ra + kLatticeStep);
                const int ca = b * kLatticeStep, cb = std::min(n, ca + kLatticeStep);
                // The fractions once per row and per column of the cell (the same values as per pixel).
                double fxs[kLatticeStep];
                for (int c = ca; c < cb; ++c) fxs[c - ca] = fractionX(c + 0.5);
                for (int r = ra; r < rb; ++r) {
                    const double fy = fractionY(r + 0.5);
                    const std::size_t row0 = static_cast<std::size_t>(r) * n + ca;
                    if (ok) {
                        interpolateRow(cb - ca, fxs, fy, n00, n01, n10, n11, &pc.demCol[row0], &pc.demRow[row0], &pc.ecef[row0]);
                        continue;
                    }
                    for (int c = ca; c < cb; ++c) {
                        const Node v = exactNode(g, dem, r + 0.5, c + 0.5, scale, origin);
                        const std::size_t idx = static_cast<std::size_t>(r) * n + c;
                        pc.demCol[idx] = v.col;
                        pc.demRow[idx] = v.row;
                        pc.ecef[idx] = {static_cast<float>(v.ecef[0]), static_cast<float>(v.ecef[1]), static_cast<float>(v.ecef[2])};
                    }
                }
            }
        }
        std::lock_guard lock(m);
        exact += localExact;
    });
    if (band && band->stopped()) throw Cancelled();
    pc.exactCells = exact;
    return pc;
}

} // namespace sarsnap::core
