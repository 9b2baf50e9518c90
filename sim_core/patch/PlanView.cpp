#include "patch/PlanView.h"

#include "base/ReleaseOnUnwind.h"
#include "patch/FeatureRaster.h"
#include "patch/PatchSampling.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <sstream>

namespace sarsnap::core {

namespace {

/// Bilinear terrain at or below this counts as sea level (DTED and SRTM store the sea as 0 m;
/// the coast then follows the interpolated half-metre contour).
constexpr double kSeaLevelM = 0.5;

/// Value in [-1, 1] at an integer lattice point: one multiply-xorshift hash (the texture needs
/// decorrelation, not cryptographic quality, and this runs 8 times per pixel).
double latticeValue(std::int64_t x, std::int64_t y, std::int64_t z)
{
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
                      static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/// Features whose bounding box can touch the patch (longitudes compared relative to the centre,
/// so the antimeridian is no edge; near a pole only latitudes are compared).
bool mayIntersect(const Feature& f, const std::array<double, 4>& patchBox, double centreLon, bool polar)
{
    if (f.bbox[3] < patchBox[1] || f.bbox[1] > patchBox[3]) return false;
    if (polar) return true;
    const double w = wrap180(f.bbox[0] - centreLon), e = w + (f.bbox[2] - f.bbox[0]);
    return !(e < patchBox[0] || w > patchBox[2]);
}

/// The terrain gradient per pixel in the patch frame from gradients at the posts (see
/// PlanView::terrainSlope), or an empty matrix where the pixels are not finer than the posts.
/// Post gradients are central differences in post units (one-sided at the window's edge);
/// the chain rule through the pixel -> post mapping (its Jacobian by central differences of the
/// pixel coordinates, which the lattice makes locally affine) turns them into rise per metre.
cv::Mat slopeFromPosts(const PixelCoordinates& pc, const DemWindow& win, double pixM)
{
    const int n = pc.n;
    if (n < 3) return {};
    auto at = [&](const UninitializedVector<double>& v, int r, int c) { return v[static_cast<std::size_t>(r) * n + c]; };
    // Posts per pixel step along the pixel axes at the centre: smooth normals only where a post
    // cell spans several pixels (elsewhere Horn on the pixels already averages over a post).
    const int m = n / 2;
    const double pcC = std::hypot(at(pc.demCol, m, m + 1) - at(pc.demCol, m, m - 1), at(pc.demRow, m, m + 1) - at(pc.demRow, m, m - 1)) / 2;
    const double pcR = std::hypot(at(pc.demCol, m + 1, m) - at(pc.demCol, m - 1, m), at(pc.demRow, m + 1, m) - at(pc.demRow, m - 1, m)) / 2;
    if (!(pcC < 1 && pcR < 1)) return {};

    const int W = win.width, H = win.height;
    std::vector<float> gc(static_cast<std::size_t>(W) * H), gr(gc.size());
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) {
            const int cl = std::max(c - 1, 0), cr = std::min(c + 1, W - 1), ru = std::max(r - 1, 0), rd = std::min(r + 1, H - 1);
            const float* v = win.values.data();
            gc[static_cast<std::size_t>(r) * W + c] = cr > cl ? (v[r * W + cr] - v[r * W + cl]) / static_cast<float>(cr - cl) : 0.0f;
            gr[static_cast<std::size_t>(r) * W + c] = rd > ru ? (v[rd * W + c] - v[ru * W + c]) / static_cast<float>(rd - ru) : 0.0f;
        }
    cv::Mat out(n, n, CV_32FC2);
    const double inv2pix = 1.0 / (2 * pixM);
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            auto* o = out.ptr<cv::Vec2f>(r);
            const int ru = std::max(r - 1, 0), rd = std::min(r + 1, n - 1);
            const double yScale = inv2pix * 2 / (rd - ru);
            for (int c = 0; c < n; ++c) {
                const double col = at(pc.demCol, r, c) - win.col0, row = at(pc.demRow, r, c) - win.row0;
                if (!(col >= 0 && row >= 0 && col <= W - 1 && row <= H - 1)) { o[c] = {0, 0}; continue; } // off the DEM: flat fallback
                const int c0 = std::min(static_cast<int>(col), std::max(0, W - 2)), r0 = std::min(static_cast<int>(row), std::max(0, H - 2));
                const int c1 = std::min(c0 + 1, W - 1), r1 = std::min(r0 + 1, H - 1);
                const double fx = col - c0, fy = row - r0;
                const std::size_t i00 = static_cast<std::size_t>(r0) * W + c0, i10 = static_cast<std::size_t>(r0) * W + c1;
                const std::size_t i01 = static_cast<std::size_t>(r1) * W + c0, i11 = static_cast<std::size_t>(r1) * W + c1;
                const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
                const double dzdc = w00 * gc[i00] + w10 * gc[i10] + w01 * gc[i01] + w11 * gc[i11];
                const double dzdr = w00 * gr[i00] + w10 * gr[i10] + w01 * gr[i01] + w11 * gr[i11];
                // Jacobian of (post col, post row) per metre along x (columns) and y (up the rows).
                const int cl = std::max(c - 1, 0), cr = std::min(c + 1, n - 1);
                const double xScale = inv2pix * 2 / (cr - cl);
                const double dcdx = (at(pc.demCol, r, cr) - at(pc.demCol, r, cl)) * xScale;
                const double drdx = (at(pc.demRow, r, cr) - at(pc.demRow, r, cl)) * xScale;
                const double dcdy = (at(pc.demCol, ru, c) - at(pc.demCol, rd, c)) * yScale;
                const double drdy = (at(pc.demRow, ru, c) - at(pc.demRow, rd, c)) * yScale;
                const double sx = dzdc * dcdx + dzdr * drdx, sy = dzdc * dcdy + dzdr * drdy;
                // A neighbour the DEM's CRS cannot place (non-finite post coordinates): flat.
                o[c] = std::isfinite(sx) && std::isfinite(sy) ? cv::Vec2f(static_cast<float>(sx), static_cast<float>(sy)) : cv::Vec2f(0, 0);
            }
        }
    });
    return out;
}

} // namespace

namespace {

/// The eight lattice values around the last cell looked up: neighbouring pixels mostly share a
/// cell (a 10 m wavelength spans four 2.4 m pixels), so a row loop hashes once per cell instead
/// of eight times per pixel. Same arithmetic, same values: a cache, not an approximation.
struct TextureCell {
    std::int64_t ix = 0, iy = 0, iz = 0;
    double wavelengthM = -1;
    double v[2][2][2]{};
};

double textureNoiseCached(double x, double y, double z, double wavelengthM, TextureCell& cell)
{
    x /= wavelengthM;
    y /= wavelengthM;
    z /= wavelengthM;
    const double fx0 = std::floor(x), fy0 = std::floor(y), fz0 = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx0), iy = static_cast<std::int64_t>(fy0), iz = static_cast<std::int64_t>(fz0);
    if (ix != cell.ix || iy != cell.iy || iz != cell.iz || wavelengthM != cell.wavelengthM) {
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                for (int c = 0; c < 2; ++c) cell.v[a][b][c] = latticeValue(ix + a, iy + b, iz + c);
        cell.ix = ix;
        cell.iy = iy;
        cell.iz = iz;
        cell.wavelengthM = wavelengthM;
    }
    auto s = [](double t) { return t * t * (3 - 2 * t); };
    const double fx = s(x - fx0), fy = s(y - fy0), fz = s(z - fz0);
    const auto& v = cell.v;
    auto lerp = [](double p, double q, double t) { return p + (q - p) * t; };
    const double x00 = lerp(v[0][0][0], v[1][0][0], fx), x10 = lerp(v[0][1][0], v[1][1][0], fx);
    const double x01 = lerp(v[0][0][1], v[1][0][1], fx), x11 = lerp(v[0][1][1], v[1][1][1], fx);
    return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
}

} // namespace

double textureNoise(double x, double y, double z, double wavelengthM)
{
    TextureCell cell;
    return textureNoiseCached(x, y, z, wavelengthM, cell);
}

const Dem& demForPatch(const Scene& scene, const PatchGeometry& g)
{
    for (const auto& d : scene.dems()) {
        double c = 0, r = 0;
        if (d->toPost(g.request().center, c, r) && c >= 0 && r >= 0 && c <= d->width() - 1 && r <= d->height() - 1) return *d;
    }
    return *scene.dems().front();
}

namespace {

/// The feature-id layer of an n x n grid (see PlanView::featureId): cull by bounding box, then
/// rasterise in priority order.
cv::Mat rasteriseFeatures(const Scene& scene, const PatchGeometry& g, int n, const PlanViewSource& source, ProgressBand& band,
                          int& drawn, int& culled)
{
    const double scale = static_cast<double>(g.grid()) / n;
    // Features: cull by bounding box, then rasterise in priority order into a feature-id layer.
    std::array<double, 4> box{1e9, 1e9, -1e9, -1e9}; // relative west, south, relative east, north
    const double lonC = g.request().center.lonDeg;
    for (double fr : {0.0, 0.5, 1.0})
        for (double fc : {0.0, 0.5, 1.0}) {
            const LatLon p = g.pixelToLatLon(fr * g.grid(), fc * g.grid());
            box[0] = std::min(box[0], wrap180(p.lonDeg - lonC)); box[2] = std::max(box[2], wrap180(p.lonDeg - lonC));
            box[1] = std::min(box[1], p.latDeg); box[3] = std::max(box[3], p.latDeg);
        }
    const bool polar = std::abs(g.request().center.latDeg) > 88.0;
    std::vector<int> order;
    for (std::size_t i = 0; i < scene.features().size(); ++i) {
        if (source.visualFeaturesOnly && scene.features()[i].sarOnly) continue; // not in the visual database
        if (mayIntersect(scene.features()[i], box, lonC, polar)) order.push_back(static_cast<int>(i));
        else ++culled;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return scene.features()[a].priority < scene.features()[b].priority;
    });
    cv::Mat ids(n, n, CV_32S, cv::Scalar(0));
    auto toPt = [&](LatLon p) {
        double row = 0, col = 0;
        g.latLonToPixel(p, row, col);
        return cv::Point2d(col / scale, row / scale);
    };
    const double pixM = g.pixelSizeM() * scale;
    // Footprints area-true: pixel centres inside (patch/FeatureRaster.h).
    std::vector<std::vector<cv::Point2d>> rings;
    for (std::size_t k = 0; k < order.size(); ++k) {
        if ((k & 255) == 0 && !band.poll()) throw Cancelled();
        const int idx = order[k];
        const Feature& f = scene.features()[idx];
        rings.resize(f.rings.size());
        for (std::size_t i = 0; i < f.rings.size(); ++i) {
            rings[i].clear();
            for (const LatLon& p : f.rings[i]) rings[i].push_back(toPt(p));
        }
        switch (f.kind) {
        case GeometryKind::Polygon: fillPolygonCentres(ids, rings, idx + 1); break;
        case GeometryKind::Line:
            if (!rings.empty()) drawLineCentres(ids, rings.front(), f.widthM / pixM, idx + 1);
            break;
        case GeometryKind::Point:
            if (!rings.empty() && !rings.front().empty()) drawPointCentres(ids, rings.front().front(), f.widthM / pixM, idx + 1);
            break;
        }
        ++drawn;
    }

    return ids;
}

/// The feature layers of the last few pixel grids. The layer depends on the scene's features and
/// on where the grid's pixels lie, not on the ownship: a new altitude, heading or range along the
/// same line of sight keeps the grid, and the features are not drawn again. The key is the
/// grid's corner and centre positions (to the last bit) and a fingerprint of the features.
class FeatureRasterCache {
public:
    struct Entry {
        std::string key;
        cv::Mat ids;
        int drawn = 0, culled = 0;
    };
    static std::string keyOf(const Scene& scene, const PatchGeometry& g, int n, const PlanViewSource& source)
    {
        std::ostringstream k;
        k << std::setprecision(17) << n << ' ' << source.visualFeaturesOnly << ' ' << &scene << ' ' << scene.sourcePath() << ' '
          << scene.features().size();
        double fp = 0;
        for (const Feature& f : scene.features()) fp += f.bbox[0] + 3 * f.bbox[1] + 5 * f.bbox[2] + 7 * f.bbox[3] + f.priority + f.widthM;
        k << ' ' << fp;
        for (double fr : {0.0, 0.5, 1.0})
            for (double fc : {0.0, 1.0}) {
                const LatLon p = g.pixelToLatLon(fr * g.grid(), fc * g.grid());
                k << ' ' << p.latDeg << ' ' << p.lonDeg;
            }
        return k.str();
    }
    bool find(const std::string& key, Entry& out)
    {
        std::lock_guard lock(m_);
        for (const Entry& e : entries_)
            if (e.key == key) {
                out = e; // shared, not copied: the layer is never written after it is drawn
                return true;
            }
        return false;
    }
    void store(Entry e)
    {
        // At most two grids and 64 MB: the cache saves redrawing, it is no store of patches.
        if (static_cast<double>(e.ids.total()) * e.ids.elemSize() > 64.0 * (1 << 20)) return;
        std::lock_guard lock(m_);
        entries_.insert(entries_.begin(), std::move(e));
        if (entries_.size() > 2) entries_.pop_back();
    }

private:
    std::mutex m_;
    std::vector<Entry> entries_;
};

FeatureRasterCache& featureRasterCache()
{
    static FeatureRasterCache cache;
    return cache;
}

/// The plan view sampled at the centres of an n x n grid over the patch.
PlanView buildAt(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, int n, ProgressBand& band,
                 const PlanViewSource& source)
{
    // A cancelled band stops the row loops early; the throw happens here, outside parallel_for_.
    auto stopIfCancelled = [&] { if (band.stopped()) throw Cancelled(); };
    const double scale = static_cast<double>(g.grid()) / n;
    const Dem& dem = demForPatch(scene, g);
    const MaterialTable& mats = scene.materials();
    PixelCoordinates pc = pixelCoordinates(g, dem, n, &band, source.latticeToleranceScale);

    PlanView pv;
    pv.exactLatticeCells = pc.exactCells;

    // Terrain: a dense window of posts covering the patch, then bilinear per pixel.
    double cmin = 1e300, cmax = -1e300, rmin = 1e300, rmax = -1e300;
    for (std::size_t i = 0; i < pc.demCol.size(); ++i) {
        if (!std::isfinite(pc.demCol[i]) || !std::isfinite(pc.demRow[i])) continue;
        cmin = std::min(cmin, pc.demCol[i]); cmax = std::max(cmax, pc.demCol[i]);
        rmin = std::min(rmin, pc.demRow[i]); rmax = std::max(rmax, pc.demRow[i]);
    }
    const int c0 = static_cast<int>(std::floor(std::max(cmin, -2.0))) - 1, r0 = static_cast<int>(std::floor(std::max(rmin, -2.0))) - 1;
    const int c1 = static_cast<int>(std::ceil(std::min(cmax, dem.width() + 1.0))) + 2;
    const int r1 = static_cast<int>(std::ceil(std::min(rmax, dem.height() + 1.0))) + 2;
    DemWindow win = readDemWindow(dem, c0, r0, std::max(1, c1 - c0), std::max(1, r1 - r0));

    cv::Mat elev(n, n, CV_32F), fallback(n, n, CV_8U), sea(n, n, CV_8U);
    // A cancel frees these off this thread (base/ReleaseOnUnwind.h: the stop waited for it).
    const ReleaseOnUnwind releaseFirst(pc, win, elev, fallback, sea, pv);
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        for (int r = rows.start; r < rows.end; ++r) {
            if (!band.advance()) return;
            for (int c = 0; c < n; ++c) {
                const std::size_t i = static_cast<std::size_t>(r) * n + c;
                const double col = pc.demCol[i], row = pc.demRow[i];
                bool fb = false;
                const bool off = !(col >= -0.5 && row >= -0.5 && col <= dem.width() - 0.5 && row <= dem.height() - 0.5);
                double h = off ? dem.voidPolicy().fallbackElevationM : win.bilinear(col, row, fb);
                if (off) fb = true;
                if (source.mesh) {
                    // Correlated mode: the visual database's polygonal surface at the pixel centre.
                    double x = 0, y = 0;
                    g.pixelToXY((r + 0.5) * scale, (c + 0.5) * scale, x, y);
                    h = source.mesh->elevationAt(x, y);
                }
                elev.at<float>(r, c) = static_cast<float>(h);
                fallback.at<std::uint8_t>(r, c) = fb ? 1 : 0;
                // The sea rule: a pixel is sea where one of its four posts is sea and the bilinear
                // terrain is at sea level, so the coast follows the interpolated 0 m contour
                // instead of the posts' staircase.
                bool isSea = false;
                if (scene.terrainOptions().seaRule && !off && h <= kSeaLevelM) {
                    const double fc = std::floor(col), fr = std::floor(row);
                    isSea = dem.isSeaAtPost(fc, fr) || dem.isSeaAtPost(fc + 1, fr) || dem.isSeaAtPost(fc, fr + 1) ||
                            dem.isSeaAtPost(fc + 1, fr + 1);
                }
                sea.at<std::uint8_t>(r, c) = isSea ? 1 : 0;
            }
        }
    });
    stopIfCancelled();
    if (params.smoothNormals && n == g.grid() && !source.mesh) pv.terrainSlope = slopeFromPosts(pc, win, g.pixelSizeM() * scale);

    // Features: drawn once per pixel grid (FeatureRasterCache).
    cv::Mat ids;
    {
        const std::string key = FeatureRasterCache::keyOf(scene, g, n, source);
        FeatureRasterCache::Entry e;
        if (!featureRasterCache().find(key, e)) {
            e.key = key;
            e.ids = rasteriseFeatures(scene, g, n, source, band, e.drawn, e.culled);
            featureRasterCache().store(e);
        }
        ids = e.ids;
        pv.featuresDrawn = e.drawn;
        pv.featuresCulled = e.culled;
    }

    // Per-pixel attributes: feature where drawn, else land cover, else the sea rule, else the
    // default material. Reflectivity with the world-anchored texture of the material.
    cv::Mat height(n, n, CV_32F), material(n, n, CV_16U), refl(n, n, CV_32F), water(n, n, CV_8U), index(n, n, CV_8U);
    const ReleaseOnUnwind releaseSecond(height, material, refl, water, index, ids);
    const auto origin = ecefOf(g.request().center);
    const bool useLandCover = !scene.landCovers().empty();
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        TextureCell cell;
        for (int r = rows.start; r < rows.end; ++r) {
            if (!band.advance()) return;
            for (int c = 0; c < n; ++c) {
                const int id = ids.at<int>(r, c);
                int mat = mats.defaultMaterial();
                double h = 0.0;
                if (id > 0) {
                    const Feature& f = scene.features()[id - 1];
                    mat = f.material;
                    h = f.heightM;
                } else {
                    bool set = false;
                    if (useLandCover) {
                        const LandCover::Cell cell = scene.landCover(g.pixelToLatLon((r + 0.5) * scale, (c + 0.5) * scale));
                        if (cell.material >= 0) { mat = cell.material; h = cell.heightM; set = true; }
                    }
                    if (!set && sea.at<std::uint8_t>(r, c)) mat = mats.seaMaterial();
                }
                const Material& m = mats.material(mat);
                const std::size_t i = static_cast<std::size_t>(r) * n + c;
                double value = mats.reflectivity8(m.reflectivityIndex);
                if (params.texture && m.textureAmplitude > 0) {
                    const auto& e = pc.ecef[i];
                    value *= 1.0 + m.textureAmplitude * textureNoiseCached(origin[0] + e[0], origin[1] + e[1], origin[2] + e[2],
                                                                           m.textureWavelengthM, cell);
                }
                height.at<float>(r, c) = static_cast<float>(h);
                material.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(mat);
                index.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(m.reflectivityIndex);
                refl.at<float>(r, c) = static_cast<float>(std::clamp(value, 0.0, 255.0));
                water.at<std::uint8_t>(r, c) = m.water || (id == 0 && sea.at<std::uint8_t>(r, c)) ? 1 : 0;
            }
        }
    });
    stopIfCancelled();

    pv.elevation = elev;
    pv.height = height;
    pv.reflectivity = refl;
    pv.material = material;
    pv.reflIndex = index;
    pv.water = water;
    pv.fallback = fallback;
    pv.featureId = ids;
    pv.fallbackFraction = cv::countNonZero(pv.fallback) / static_cast<double>(n) / n;
    pv.anyWater = cv::countNonZero(pv.water) > 0;
    double hmax = 0;
    cv::minMaxLoc(pv.height, nullptr, &hmax);
    pv.any3d = hmax > 0;
    return pv;
}

} // namespace

PlanView buildPlanView(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, const Progress* progress,
                       double fromPercent, double toPercent)
{
    return buildPlanView(scene, g, params, PlanViewSource{}, progress, fromPercent, toPercent);
}

PlanView buildPlanView(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, const PlanViewSource& source,
                       const Progress* progress, double fromPercent, double toPercent)
{
    const int ss = params.supersample; // 1..4, checked by validateRequest
    const long n = g.grid();
    ProgressBand band(progress, fromPercent, toPercent, 2 * n * (ss > 1 ? 1 + ss : 1)); // two row passes per grid
    PlanView pv = buildAt(scene, g, params, g.grid(), band, source);
    if (ss > 1) {
        const ReleaseOnUnwind releaseCoarse(pv); // a cancel in the fine pass: see base/ReleaseOnUnwind.h
        // Supersampling anti-aliases the reflectivity only: elevation, heights, materials and
        // the water flag stay point samples at the pixel centres, which is what the shadow sweep
        // and the normals must see (an averaged building edge is half a wall, not a better one).
        const PlanView fine = buildAt(scene, g, params, g.grid() * ss, band, source);
        cv::resize(fine.reflectivity, pv.reflectivity, pv.reflectivity.size(), 0, 0, cv::INTER_AREA);
    }
    return pv;
}

} // namespace sarsnap::core
