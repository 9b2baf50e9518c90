#include "patch/TerrainMesh.h"

#include "base/Units.h"
#include "patch/PlanView.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

namespace sarsnap::core {

namespace {

/// Posts a side of the mesh grid: 1024 cells, enough for 2,097,152 triangles (the largest budget
/// is 1,000,000) and, over the 65 km of the default request, finer than a 3" DEM's posts.
constexpr int kTile = 1024;
constexpr int kGrid = kTile + 1;
/// Geographic coordinates are exact every kLatticeStep posts and bilinear in between (over the
/// at most 200 m between lattice nodes of a 200 km region the azimuthal-equidistant inverse is
/// linear to well under a centimetre).
constexpr int kLatticeStep = 8;

using Clock = std::chrono::steady_clock;

GeometryLimits regionLimits()
{
    GeometryLimits l;
    l.maxRangeNmi = 1e6;
    l.minGrid = 3;
    l.maxGrid = 1 << 16;
    l.minScaleNmi = 0;
    l.maxScaleNmi = 1e6;
    return l;
}

struct Tri {
    int ax, ay, bx, by, cx, cy;
};

/// Whether the bisection of triangle (a, b, c) (hypotenuse a-b) is taken at `threshold`.
inline bool splits(const TerrainMesh& m, int ax, int ay, int bx, int by, int cx, int cy)
{
    if (std::abs(ax - cx) + std::abs(ay - cy) <= 1) return false; // finest level
    const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
    return m.errors[static_cast<std::size_t>(my) * m.gridSize + mx] > m.threshold;
}

long countTriangles(const TerrainMesh& m, int ax, int ay, int bx, int by, int cx, int cy)
{
    if (!splits(m, ax, ay, bx, by, cx, cy)) return 1;
    const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
    return countTriangles(m, cx, cy, ax, ay, mx, my) + countTriangles(m, bx, by, cx, cy, mx, my);
}

long countAll(const TerrainMesh& m)
{
    return countTriangles(m, 0, 0, kTile, kTile, kTile, 0) + countTriangles(m, kTile, kTile, 0, 0, 0, kTile);
}

void emit(TerrainMesh& m, std::vector<std::int32_t>& index, int ax, int ay, int bx, int by, int cx, int cy)
{
    if (splits(m, ax, ay, bx, by, cx, cy)) {
        const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
        emit(m, index, cx, cy, ax, ay, mx, my);
        emit(m, index, bx, by, cx, cy, mx, my);
        return;
    }
    const double h = 0.5 * (m.gridSize - 1), s = m.postSpacingM;
    auto vertex = [&](int x, int y) {
        const std::size_t k = static_cast<std::size_t>(y) * m.gridSize + x;
        if (index[k] < 0) {
            index[k] = static_cast<std::int32_t>(m.vertices.size());
            m.vertices.push_back({static_cast<float>((x - h) * s), static_cast<float>((h - y) * s), m.posts[k]});
            m.vertexPost.push_back({x, y});
        }
        return index[k];
    };
    std::array<std::int32_t, 3> t{vertex(ax, ay), vertex(bx, by), vertex(cx, cy)};
    // Grid rows run against the patch's y, which mirrors the winding: make it counter-clockwise
    // seen from above in the patch frame.
    const auto& p = m.vertices[t[0]];
    const auto& q = m.vertices[t[1]];
    const auto& r = m.vertices[t[2]];
    if ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) < 0) std::swap(t[1], t[2]);
    m.triangles.push_back(t);
}

/// Side of point (px, py) relative to the directed line o -> d (positive: left).
inline double side(double ox, double oy, double dx, double dy, double px, double py)
{
    return (dx - ox) * (py - oy) - (dy - oy) * (px - ox);
}

} // namespace

double terrainMeshSideM(const PatchGeometry& g)
{
    const double patch = g.sideM();
    const double wanted = 2.0 * (g.centerRangeM() + patch); // the ownship inside, as much beyond
    return std::clamp(wanted, 3.0 * patch, std::max(200e3, 3.0 * patch));
}

PatchGeometry TerrainMesh::regionGeometry() const { return PatchGeometry(region, regionLimits()); }

double TerrainMesh::elevationAt(double xM, double yM) const
{
    const double h = 0.5 * (gridSize - 1);
    const double u = std::clamp(xM / postSpacingM + h, 0.0, 2 * h);
    const double v = std::clamp(h - yM / postSpacingM, 0.0, 2 * h);
    const int n = gridSize - 1;
    // The two root triangles share the diagonal (0, 0) - (n, n).
    Tri t = u >= v ? Tri{0, 0, n, n, n, 0} : Tri{n, n, 0, 0, 0, n};
    while (splits(*this, t.ax, t.ay, t.bx, t.by, t.cx, t.cy)) {
        const int mx = (t.ax + t.bx) >> 1, my = (t.ay + t.by) >> 1;
        // Children (c, a, m) and (b, c, m), divided by the line c -> m.
        const double sp = side(t.cx, t.cy, mx, my, u, v), sa = side(t.cx, t.cy, mx, my, t.ax, t.ay);
        if ((sp >= 0) == (sa >= 0)) t = {t.cx, t.cy, t.ax, t.ay, mx, my};
        else t = {t.bx, t.by, t.cx, t.cy, mx, my};
    }
    // Barycentric weights in grid coordinates (an affine image of the patch frame).
    const double det = side(t.ax, t.ay, t.bx, t.by, t.cx, t.cy);
    const double wa = side(t.bx, t.by, t.cx, t.cy, u, v) / det;
    const double wb = side(t.cx, t.cy, t.ax, t.ay, u, v) / det;
    const double wc = 1.0 - wa - wb;
    auto z = [&](int x, int y) { return static_cast<double>(posts[static_cast<std::size_t>(y) * gridSize + x]); };
    return wa * z(t.ax, t.ay) + wb * z(t.bx, t.by) + wc * z(t.cx, t.cy);
}

TerrainMesh buildTerrainMesh(const Scene& scene, const PatchGeometry& g, int polygonBudget, const Progress* progress)
{
    const auto t0 = Clock::now();
    TerrainMesh m;
    m.budget = std::clamp(polygonBudget, 2, kMaxPolygonBudget);
    m.gridSize = kGrid;
    m.patchSideM = g.sideM();
    const double side = terrainMeshSideM(g);
    m.postSpacingM = side / kTile;
    m.region = g.request();
    m.region.grid = kGrid;
    m.region.scaleNmi = mToNmi(m.postSpacingM * kGrid); // pixel centres of kGrid pixels = the posts
    const PatchGeometry region = m.regionGeometry();

    // Geographic position of every post: exact on a lattice, bilinear in between (longitudes
    // relative to the centre, so the antimeridian is no seam).
    constexpr int kNodes = kTile / kLatticeStep + 1;
    const double lonC = g.request().center.lonDeg;
    std::vector<LatLon> nodes(static_cast<std::size_t>(kNodes) * kNodes);
    for (int j = 0; j < kNodes; ++j)
        for (int i = 0; i < kNodes; ++i) {
            LatLon p = region.pixelToLatLon(j * kLatticeStep + 0.5, i * kLatticeStep + 0.5);
            p.lonDeg = lonC + wrap180(p.lonDeg - lonC);
            nodes[static_cast<std::size_t>(j) * kNodes + i] = p;
        }
    checkCancel(progress);
    const std::size_t count = static_cast<std::size_t>(kGrid) * kGrid;
    std::vector<LatLon> pts(count);
    cv::parallel_for_(cv::Range(0, kGrid), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            const int j = std::min(r / kLatticeStep, kNodes - 2);
            const double fr = (r - j * kLatticeStep) / double(kLatticeStep);
            for (int c = 0; c < kGrid; ++c) {
                const int i = std::min(c / kLatticeStep, kNodes - 2);
                const double fc = (c - i * kLatticeStep) / double(kLatticeStep);
                const LatLon& p00 = nodes[static_cast<std::size_t>(j) * kNodes + i];
                const LatLon& p01 = nodes[static_cast<std::size_t>(j) * kNodes + i + 1];
                const LatLon& p10 = nodes[static_cast<std::size_t>(j + 1) * kNodes + i];
                const LatLon& p11 = nodes[static_cast<std::size_t>(j + 1) * kNodes + i + 1];
                auto mix = [&](double a, double b, double cc, double d) {
                    return (1 - fr) * ((1 - fc) * a + fc * b) + fr * ((1 - fc) * cc + fc * d);
                };
                pts[static_cast<std::size_t>(r) * kGrid + c] = {mix(p00.latDeg, p01.latDeg, p10.latDeg, p11.latDeg),
                                                                wrap180(mix(p00.lonDeg, p01.lonDeg, p10.lonDeg, p11.lonDeg))};
            }
        }
    });
    checkCancel(progress);
    // Elevation: bilinear in a dense window of the patch's DEM (as the plan view reads it); posts
    // off that DEM, or a window too large to read at once, go through the scene (every DEM).
    m.posts.assign(count, 0.0f);
    const Dem& dem = demForPatch(scene, g);
    std::vector<double> col(count), row(count);
    dem.toPostMany(pts.data(), count, col.data(), row.data());
    double cmin = 1e300, cmax = -1e300, rmin = 1e300, rmax = -1e300;
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(col[i]) || !std::isfinite(row[i])) continue;
        cmin = std::min(cmin, col[i]);
        cmax = std::max(cmax, col[i]);
        rmin = std::min(rmin, row[i]);
        rmax = std::max(rmax, row[i]);
    }
    cmin = std::max(cmin, -2.0);
    rmin = std::max(rmin, -2.0);
    cmax = std::min(cmax, dem.width() + 1.0);
    rmax = std::min(rmax, dem.height() + 1.0);
    std::vector<std::uint8_t> viaScene(count, 1);
    if (cmax > cmin && rmax > rmin && (cmax - cmin) * (rmax - rmin) < 6000.0 * 6000.0) {
        const int c0 = static_cast<int>(std::floor(cmin)) - 1, r0 = static_cast<int>(std::floor(rmin)) - 1;
        const int c1 = static_cast<int>(std::ceil(cmax)) + 2, r1 = static_cast<int>(std::ceil(rmax)) + 2;
        const DemWindow win = readDemWindow(dem, c0, r0, std::max(1, c1 - c0), std::max(1, r1 - r0));
        cv::parallel_for_(cv::Range(0, kGrid), [&](const cv::Range& rows) {
            for (int r = rows.start; r < rows.end; ++r)
                for (int c = 0; c < kGrid; ++c) {
                    const std::size_t i = static_cast<std::size_t>(r) * kGrid + c;
                    const bool on = col[i] >= -0.5 && row[i] >= -0.5 && col[i] <= dem.width() - 0.5 && row[i] <= dem.height() - 0.5;
                    if (!on) continue;
                    bool fb = false;
                    m.posts[i] = static_cast<float>(win.bilinear(col[i], row[i], fb));
                    viaScene[i] = 0;
                }
        });
    }
    checkCancel(progress);
    std::vector<LatLon> rest;
    std::vector<std::size_t> restIndex;
    for (std::size_t i = 0; i < count; ++i)
        if (viaScene[i]) {
            rest.push_back(pts[i]);
            restIndex.push_back(i);
        }
    if (!rest.empty()) {
        std::vector<ElevationSample> e(rest.size());
        scene.elevations(rest.data(), rest.size(), e.data());
        for (std::size_t k = 0; k < rest.size(); ++k) m.posts[restIndex[k]] = static_cast<float>(e[k].elevationM);
    }

    // Screen-space weight of a post: range from the ownship to the patch centre over the range to
    // the post (no more than 10: the terrain under the aircraft is seen, but not 100 times better).
    const double h = 0.5 * kTile, s = m.postSpacingM;
    const double ox = g.radarX(), oy = g.radarY(), oz = g.radarAltM();
    const double zc = m.posts[static_cast<std::size_t>(kTile / 2) * kGrid + kTile / 2];
    const double refRange = std::hypot(ox, oy, oz - zc);
    auto weight = [&](int x, int y, double z) {
        const double dx = (x - h) * s - ox, dy = (h - y) * s - oy, dz = z - oz;
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        return refRange / std::max(d, 0.1 * refRange);
    };

    // Bisection errors, smallest triangles first (Martini's level order), so that a post's error
    // includes those of every bisection below it before a larger triangle reads it.
    m.errors.assign(m.posts.size(), 0.0f);
    const long numTriangles = 2L * kTile * kTile - 2, numParents = numTriangles - static_cast<long>(kTile) * kTile;
    const auto& z = m.posts;
    auto at = [&](int x, int y) { return static_cast<std::size_t>(y) * kGrid + x; };
    for (long i = numTriangles - 1; i >= 0; --i) {
        if ((i & 0xFFFF) == 0) checkCancel(progress);
        long id = i + 2;
        int ax = 0, ay = 0, bx = 0, by = 0, cx = 0, cy = 0;
        if (id & 1) {
            bx = by = cx = kTile;
        } else {
            ax = ay = cy = kTile;
        }
        while ((id >>= 1) > 1) {
            const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
            if (id & 1) {
                bx = ax;
                by = ay;
                ax = cx;
                ay = cy;
            } else {
                ax = bx;
                ay = by;
                bx = cx;
                by = cy;
            }
            cx = mx;
            cy = my;
        }
        const int mx = (ax + bx) >> 1, my = (ay + by) >> 1;
        const int rx = mx + my - ay, ry = my + ax - mx; // the right-angle corner
        const std::size_t mid = at(mx, my);
        const double interp = 0.5 * (z[at(ax, ay)] + z[at(bx, by)]);
        float e = static_cast<float>(std::abs(interp - z[mid]) * weight(mx, my, z[mid]));
        e = std::max(e, m.errors[mid]);
        if (i < numParents) {
            e = std::max({e, m.errors[at((ax + rx) >> 1, (ay + ry) >> 1)], m.errors[at((bx + rx) >> 1, (by + ry) >> 1)]});
        }
        m.errors[mid] = e;
    }

    // The polygon budget: the smallest threshold whose mesh has at most `budget` triangles. The
    // count only falls as the threshold rises, and non-negative floats order as their bit
    // patterns, so a bisection on the bits finds it exactly.
    m.threshold = -1.0f; // every bisection
    if (countAll(m) > m.budget) {
        float maxErr = 0;
        for (float e : m.errors) maxErr = std::max(maxErr, e);
        std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(maxErr); // count(hi) == 2 <= budget
        while (lo < hi) {
            checkCancel(progress);
            const std::uint32_t mid = lo + (hi - lo) / 2;
            m.threshold = std::bit_cast<float>(mid);
            if (countAll(m) <= m.budget) hi = mid;
            else lo = mid + 1;
        }
        m.threshold = std::bit_cast<float>(hi);
    }

    std::vector<std::int32_t> index(m.posts.size(), -1);
    emit(m, index, 0, 0, kTile, kTile, kTile, 0);
    emit(m, index, kTile, kTile, 0, 0, 0, kTile);

    // Error against the DEM as sampled at the posts, over the region and inside the patch.
    const double half = 0.5 * m.patchSideM;
    std::vector<double> rowMax(kGrid, 0), rowSq(kGrid, 0), rowPMax(kGrid, 0), rowPSq(kGrid, 0);
    std::vector<long> rowPN(kGrid, 0);
    cv::parallel_for_(cv::Range(0, kGrid), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r)
            for (int c = 0; c < kGrid; ++c) {
                const double x = (c - h) * s, y = (h - r) * s;
                const double d = std::abs(m.elevationAt(x, y) - z[at(c, r)]);
                rowMax[r] = std::max(rowMax[r], d);
                rowSq[r] += d * d;
                if (std::abs(x) <= half && std::abs(y) <= half) {
                    rowPMax[r] = std::max(rowPMax[r], d);
                    rowPSq[r] += d * d;
                    ++rowPN[r];
                }
            }
    });
    double sq = 0, psq = 0;
    long pn = 0;
    for (int r = 0; r < kGrid; ++r) {
        m.maxErrorM = std::max(m.maxErrorM, rowMax[r]);
        m.patchMaxErrorM = std::max(m.patchMaxErrorM, rowPMax[r]);
        sq += rowSq[r];
        psq += rowPSq[r];
        pn += rowPN[r];
    }
    m.rmsErrorM = std::sqrt(sq / static_cast<double>(m.posts.size()));
    m.patchRmsErrorM = pn > 0 ? std::sqrt(psq / pn) : 0.0;
    m.buildMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return m;
}

} // namespace sarsnap::core
