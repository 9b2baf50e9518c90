#include "patch/OuterFeatures.h"

#include "base/Units.h"
#include "patch/Shadows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace sarsnap::core {

namespace {

struct Pt {
    double r, c; ///< extended-grid pixel coordinates (centres at +0.5)
};

/// The frame rows r0..r1 and columns c0..c1 (clipped to the E x E frame) whose pixel centres the
/// rings can cover; false when they cover none of the frame outside the patch (no vertex, all
/// off the frame, or wholly inside the patch, whose own surface has them).
bool ringBounds(const std::vector<std::vector<Pt>>& rings, int N, int M, int& r0, int& r1, int& c0, int& c1)
{
    const int E = N + 2 * M;
    double rmin = 1e300, rmax = -1e300, cmin = 1e300, cmax = -1e300;
    for (const auto& ring : rings)
        for (const Pt& p : ring) {
            rmin = std::min(rmin, p.r);
            rmax = std::max(rmax, p.r);
            cmin = std::min(cmin, p.c);
            cmax = std::max(cmax, p.c);
        }
    if (!(rmin <= rmax) || !(cmin <= cmax)) return false; // no vertex (or none finite)
    // Beyond the frame by more than it spans: off it (and the casts below stay in range).
    if (rmax < -1 || cmax < -1 || rmin > E + 1 || cmin > E + 1) return false;
    r0 = std::max(0, static_cast<int>(std::floor(rmin - 0.5)));
    r1 = std::min(E - 1, static_cast<int>(std::ceil(std::min(rmax, E + 1.0) + 0.5)));
    c0 = std::max(0, static_cast<int>(std::floor(cmin - 0.5)));
    c1 = std::min(E - 1, static_cast<int>(std::ceil(std::min(cmax, E + 1.0) + 0.5)));
    if (r0 > r1 || c0 > c1) return false;
    return !(r0 >= M && r1 < M + N && c0 >= M && c1 < M + N);
}

/// A covered frame pixel's value, its tile stored on first use.
float& coverCell(OuterFeatures& out, int r, int c)
{
    constexpr int T = OuterFeatures::kTile;
    int& t = out.tileIndex[static_cast<std::size_t>(r / T) * out.tilesPerSide + c / T];
    if (t < 0) {
        t = static_cast<int>(out.tiles.size() / (T * T));
        out.tiles.resize(out.tiles.size() + T * T, OuterFeatures::kNone);
    }
    return out.tiles[static_cast<std::size_t>(t) * T * T + (r % T) * T + c % T];
}

/// Even-odd scanline fill of pixel centres inside the rings, frame pixels only, keeping the
/// highest top where footprints overlap, into `out` (each pixel's frame index r E + c added to
/// `covered` when first covered), within `bounds`, the rings' ringBounds (rows r0, r1, columns
/// c0, c1). Each edge adds its crossings to the rows it spans (an edge table), so a large
/// footprint costs its edges plus its crossings, not its edges on every row.
void fillRings(const std::vector<std::vector<Pt>>& rings, const std::array<int, 4>& bounds, float top, int N, int M, OuterFeatures& out,
               std::vector<long>& covered, bool& any)
{
    const int r0 = bounds[0], r1 = bounds[1], cb0 = bounds[2], cb1 = bounds[3];
    std::vector<std::vector<double>> xs(static_cast<std::size_t>(r1 - r0 + 1));
    for (const auto& ring : rings)
        for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
            const Pt& a = ring[i];
            const Pt& b = ring[(i + 1) % n];
            // Rows whose centre line y = r + 0.5 the edge crosses: (a.r <= y) != (b.r <= y).
            const double lo = std::min(a.r, b.r), hi = std::max(a.r, b.r);
            if (!(lo <= hi) || hi < r0 - 1.0 || lo > r1 + 1.0) continue; // NaN, or no row of the frame
            const int ra = std::max(r0, static_cast<int>(std::floor(lo - 0.5)) - 1),
                      rb = std::min(r1, static_cast<int>(std::ceil(hi - 0.5)) + 1);
            for (int r = ra; r <= rb; ++r) {
                const double y = r + 0.5;
                if ((a.r <= y) == (b.r <= y)) continue;
                xs[static_cast<std::size_t>(r - r0)].push_back(a.c + (y - a.r) / (b.r - a.r) * (b.c - a.c));
            }
        }
    for (int r = r0; r <= r1; ++r) {
        std::vector<double>& x = xs[static_cast<std::size_t>(r - r0)];
        std::sort(x.begin(), x.end());
        const bool innerRow = r >= M && r < M + N;
        for (std::size_t k = 0; k + 1 < x.size(); k += 2) {
            // Pixel centres c + 0.5 within [x[k], x[k + 1]), inside the rings' column bounds.
            const int c0 = std::max(cb0, static_cast<int>(std::ceil(std::max(x[k], cb0 - 1.0) - 0.5)));
            const int c1 = std::min(cb1, static_cast<int>(std::ceil(std::min(x[k + 1], cb1 + 1.0) - 0.5)) - 1);
            for (int c = c0; c <= c1; ++c) {
                if (innerRow && c >= M && c < M + N) continue; // the patch's own surface has it
                float& v = coverCell(out, r, c);
                if (v == OuterFeatures::kNone) covered.push_back(static_cast<long>(r) * out.frame + c);
                v = std::max(v, top);
                any = true;
            }
        }
    }
}

/// The lowest value of rows r0..r1 - 1 of a CV_32F matrix (NaN passed over).
float lowestInRows(const cv::Mat& m, int r0, int r1)
{
    float low = std::numeric_limits<float>::infinity();
    for (int r = r0; r < r1; ++r) {
        const float* v = m.ptr<float>(r);
        for (int c = 0; c < m.cols; ++c) low = v[c] < low ? v[c] : low;
    }
    return low;
}

/// cv::minMaxLoc's minimum without its locations, in two halves on the threads: a third of
/// minMaxLoc's time on a 1024 x 1024 surface.
double lowestValue(const cv::Mat& m)
{
    float half[2];
    cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& range) {
        for (int h = range.start; h < range.end; ++h) half[h] = lowestInRows(m, m.rows * h / 2, m.rows * (h + 1) / 2);
    });
    return std::min(half[0], half[1]);
}

} // namespace

OuterFeatures outerFeatureTops(const Scene& scene, const PatchGeometry& g, const cv::Mat& patchSurface)
{
    OuterFeatures out;
    double hmax = 0;
    for (const Feature& f : scene.features()) hmax = std::max(hmax, f.heightM);
    if (hmax <= 0) return out;
    const int N = g.grid();
    const double pix = g.pixelSizeM(), half = g.sideM() / 2;
    const double smin = lowestValue(patchSurface);
    double D = 0;
    for (double cx : {-half, half})
        for (double cy : {-half, half}) D = std::max(D, std::hypot(cx - g.radarX(), cy - g.radarY()));
    // The radar over the patch: nothing stands between; features beside it are the next patch's.
    if (std::abs(g.radarX()) <= half && std::abs(g.radarY()) <= half) return out;
    const double A = g.radarAltM() - smin;
    const double cap = half;
    out.reachM = A > hmax ? hmax * D / (A - hmax) : 1e300;
    out.capped = out.reachM > cap;
    const double reach = std::min(out.reachM, cap);
    const int M = std::max(1, static_cast<int>(std::ceil(reach / pix)) + 1);
    const int E = N + 2 * M;

    // The frame's extent in degrees, for culling (the patch's corners pushed out by the reach).
    double west = 1e300, east = -1e300, south = 1e300, north = -1e300;
    for (double fr : {-M * 1.0, N + M * 1.0})
        for (double fc : {-M * 1.0, N + M * 1.0}) {
            const LatLon q = g.pixelToLatLon(fr, fc);
            west = std::min(west, q.lonDeg);
            east = std::max(east, q.lonDeg);
            south = std::min(south, q.latDeg);
            north = std::max(north, q.latDeg);
        }
    // Terrain under a frame pixel: lat/lon from the patch's local affine map (second-order error
    // about r^2 / 2R: under a metre over a few kilometres, far below a DEM post).
    const LatLon c0 = g.pixelToLatLon(N / 2.0, N / 2.0), cr = g.pixelToLatLon(N / 2.0 + 1, N / 2.0),
                 cc = g.pixelToLatLon(N / 2.0, N / 2.0 + 1);
    auto latLonOf = [&](double r, double c) {
        const double dr = r - N / 2.0, dc = c - N / 2.0;
        return LatLon{c0.latDeg + dr * (cr.latDeg - c0.latDeg) + dc * (cc.latDeg - c0.latDeg),
                      c0.lonDeg + dr * (cr.lonDeg - c0.lonDeg) + dc * (cc.lonDeg - c0.lonDeg)};
    };

    // Inverse of the local map (row, col) -> (lat, lon) at the patch centre.
    const double j00 = cr.latDeg - c0.latDeg, j01 = cc.latDeg - c0.latDeg, j10 = cr.lonDeg - c0.lonDeg, j11 = cc.lonDeg - c0.lonDeg;
    const double det = j00 * j11 - j01 * j10;
    const double inv[4] = {j11 / det, -j01 / det, -j10 / det, j00 / det};
    // A feature wholly inside the patch is the patch surface's own (ringBounds drops it), known
    // without projecting it: its bounding box's corners by the local map from the patch centre,
    // more than `inner` pixels inside the edges. The margin covers the map's error against the
    // exact projection below, two pixels, and a line's or point's own half width. The map's error
    // grows as x y tan(lat) / R across the patch (the meridians converge): 5 m, 0.4 % of the side
    // and twice that term at the corners (a 10 nmi patch at 60 N: 74 m of it); towards a pole the
    // margin grows without bound and nothing is skipped.
    const double tanLat = std::abs(std::tan(c0.latDeg * kDegToRad));
    const double mapErrorPx = (5.0 + 4e-3 * g.sideM() + 2.0 * half * half * (1.0 + tanLat) / 6.3e6) / pix;
    auto wellInside = [&](const Feature& f) {
        const double inner = 2.0 + mapErrorPx + (f.kind == GeometryKind::Polygon ? 0.0 : std::max(f.widthM, pix) / 2 / pix);
        for (int k = 0; k < 4; ++k) {
            const double dlat = f.bbox[k < 2 ? 1 : 3] - c0.latDeg, dlon = f.bbox[k % 2 == 0 ? 0 : 2] - c0.lonDeg;
            const double r = N / 2.0 + inv[0] * dlat + inv[1] * dlon, c = N / 2.0 + inv[2] * dlat + inv[3] * dlon;
            if (!(r > inner && r < N - inner && c > inner && c < N - inner)) return false;
        }
        return true;
    };
    // Candidates first: most patches have none near them, and then nothing is allocated.
    std::vector<const Feature*> near;
    for (const Feature& f : scene.features()) {
        if (f.heightM <= 0) continue;
        // bbox: west, south, east, north
        if (f.bbox[2] < west || f.bbox[0] > east || f.bbox[3] < south || f.bbox[1] > north) continue;
        if (wellInside(f)) continue;
        near.push_back(&f);
    }
    if (near.empty()) return out;
    // The footprints in frame pixels first, then one window of the frame around those that
    // reach it (the whole frame is up to twice the patch a side: 16 MB to fill at 1024).
    struct Shape {
        std::vector<std::vector<Pt>> rings;
        float top;
    };
    // Each footprint's projection on its own (one geodesic a feature: in parallel), then the
    // window and the fill in feature order (overlaps keep the highest top: any order would do,
    // this one is fixed).
    std::vector<Shape> all(near.size());
    std::vector<std::array<int, 4>> bounds(near.size(), {0, -1, 0, -1});
    cv::parallel_for_(cv::Range(0, static_cast<int>(near.size())), [&](const cv::Range& range) {
        for (int j = range.start; j < range.end; ++j) {
            const Feature& f = *near[static_cast<std::size_t>(j)];
            std::vector<std::vector<Pt>>& rings = all[static_cast<std::size_t>(j)].rings;
            all[static_cast<std::size_t>(j)].top = static_cast<float>(f.heightM);
            // One exact projection per feature (its first vertex), the rest by the patch's local
            // linear map from there: footprints are small, the map's rotation across the frame
            // (meridian convergence, under 1e-3 rad) moves a vertex 200 m away by under 0.2 m.
            if (f.rings.empty() || f.rings.front().empty()) continue;
            const LatLon anchor = f.rings.front().front();
            double ar = 0, ac = 0;
            g.latLonToPixel(anchor, ar, ac);
            auto toPt = [&](LatLon p) {
                const double dlat = p.latDeg - anchor.latDeg, dlon = p.lonDeg - anchor.lonDeg;
                return Pt{ar + M + inv[0] * dlat + inv[1] * dlon, ac + M + inv[2] * dlat + inv[3] * dlon};
            };
            if (f.kind == GeometryKind::Polygon) {
                for (const auto& ring : f.rings) {
                    rings.emplace_back();
                    for (const LatLon& p : ring) rings.back().push_back(toPt(p));
                }
            } else if (f.kind == GeometryKind::Line) {
                // Each segment as a rectangle of the line's width (at least one pixel).
                const double w = std::max(f.widthM, pix) / 2 / pix;
                const auto& line = f.rings.front();
                for (std::size_t i = 0; i + 1 < line.size(); ++i) {
                    const Pt a = toPt(line[i]), b = toPt(line[i + 1]);
                    const double l = std::hypot(b.r - a.r, b.c - a.c);
                    if (l <= 0) continue;
                    const double nr = -(b.c - a.c) / l * w, nc = (b.r - a.r) / l * w;
                    rings.push_back({{a.r + nr, a.c + nc}, {b.r + nr, b.c + nc}, {b.r - nr, b.c - nc}, {a.r - nr, a.c - nc}});
                }
            } else {
                const Pt p = toPt(f.rings.front().front());
                const double rad = std::max(f.widthM, pix) / 2 / pix;
                rings.emplace_back();
                for (int k = 0; k < 16; ++k)
                    rings.back().push_back({p.r + rad * std::sin(k * 0.3926990817), p.c + rad * std::cos(k * 0.3926990817)});
            }
            auto& b = bounds[static_cast<std::size_t>(j)];
            if (!ringBounds(rings, N, M, b[0], b[1], b[2], b[3])) b = {0, -1, 0, -1};
        }
    });
    if (std::none_of(bounds.begin(), bounds.end(), [](const std::array<int, 4>& b) { return b[0] <= b[1]; })) return out;
    out.frame = E;
    out.tilesPerSide = (E + OuterFeatures::kTile - 1) / OuterFeatures::kTile;
    out.tileIndex.assign(static_cast<std::size_t>(out.tilesPerSide) * out.tilesPerSide, -1);
    std::vector<long> covered; // frame indices, in the order the fill first covers them
    for (std::size_t j = 0; j < near.size(); ++j) {
        if (bounds[j][0] > bounds[j][1]) continue; // nothing in the frame
        bool any = false;
        const std::size_t before = covered.size();
        fillRings(all[j].rings, bounds[j], all[j].top, N, M, out, covered, any);
        if (any && covered.size() > before) ++out.features;
    }
    out.pixels = static_cast<long>(covered.size());
    if (out.pixels == 0) return out;
    // Terrain + height at the covered pixels, the DEM sampled in one batch.
    std::vector<LatLon> pts(covered.size());
    for (std::size_t i = 0; i < covered.size(); ++i) pts[i] = latLonOf(covered[i] / E - M + 0.5, covered[i] % E - M + 0.5);
    std::vector<ElevationSample> el(pts.size());
    scene.elevations(pts.data(), pts.size(), el.data());
    for (std::size_t i = 0; i < covered.size(); ++i) {
        float& v = coverCell(out, static_cast<int>(covered[i] / E), static_cast<int>(covered[i] % E));
        v = static_cast<float>(el[i].elevationM + v);
    }
    out.margin = M;
    return out;
}

double outerHorizon(const OuterFeatures& outer, const PatchGeometry& g, double ox, double oy, double altM, double twoRe, double ux,
                    double uy, double t0, double stepM, double tangent)
{
    if (outer.empty()) return tangent;
    const double pix = g.pixelSizeM(), cN = g.grid() / 2.0;
    // Pixel coordinates along the ray are linear in the distance.
    const double c0 = ox / pix + cN, r0 = cN - oy / pix, dc = ux / pix, dr = -uy / pix;
    const int Mg = outer.margin;
    for (double d = std::max(stepM, t0 - Mg * pix * 1.5); d < t0; d += stepM) {
        const float v = outer.top(static_cast<int>(std::floor(r0 + d * dr)) + Mg, static_cast<int>(std::floor(c0 + d * dc)) + Mg);
        if (v == OuterFeatures::kNone) continue;
        tangent = std::min(tangent, depressionTangent(altM, v, d, twoRe));
    }
    return tangent;
}

} // namespace sarsnap::core
