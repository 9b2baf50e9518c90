#include "patch/PlanView.h"

#include "base/CpuDispatch.h"
#include "base/Error.h"
#include "base/ReleaseOnUnwind.h"
#include "patch/FeatureRaster.h"
#include "patch/PatchSampling.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>

namespace sarsnap::core {

namespace {

/// Bilinear terrain at or below this counts as sea level (DTED and SRTM store the sea as 0 m;
/// the coast then follows the interpolated half-metre contour).
constexpr double kSeaLevelM = 0.5;

/// Value in [-1, 1] at an integer lattice point: one multiply-xorshift hash (the texture needs
/// decorrelation, not cryptographic quality, and this runs 8 times per pixel, vectorised).
inline double latticeValue(std::int64_t x, std::int64_t y, std::int64_t z)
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

/// Gradients at the posts of a DEM window in post units: central differences (one-sided at the
/// window's edge), the tangents of a Catmull-Rom patch.
struct PostGradients {
    std::vector<float> dzdc, dzdr;
};

PostGradients postGradients(const DemWindow& win)
{
    const int W = win.width, H = win.height;
    PostGradients g;
    g.dzdc.resize(static_cast<std::size_t>(W) * H);
    g.dzdr.resize(g.dzdc.size());
    const float* v = win.values.data();
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) {
            const int cl = std::max(c - 1, 0), cr = std::min(c + 1, W - 1), ru = std::max(r - 1, 0), rd = std::min(r + 1, H - 1);
            g.dzdc[static_cast<std::size_t>(r) * W + c] = cr > cl ? (v[r * W + cr] - v[r * W + cl]) / static_cast<float>(cr - cl) : 0.0f;
            g.dzdr[static_cast<std::size_t>(r) * W + c] = rd > ru ? (v[rd * W + c] - v[ru * W + c]) / static_cast<float>(rd - ru) : 0.0f;
        }
    return g;
}

/// Whether the plan view carries PlanView::terrainSlope: only where a post cell spans several
/// pixels along both pixel axes at the patch centre (elsewhere Horn on the pixels already
/// averages over a post).
bool pixelsFinerThanPosts(const PixelCoordinates& pc)
{
    const int n = pc.n;
    if (n < 3) return false;
    auto at = [&](const UninitializedVector<double>& v, int r, int c) { return v[static_cast<std::size_t>(r) * n + c]; };
    const int m = n / 2;
    const double pcC = std::hypot(at(pc.demCol, m, m + 1) - at(pc.demCol, m, m - 1), at(pc.demRow, m, m + 1) - at(pc.demRow, m, m - 1)) / 2;
    const double pcR = std::hypot(at(pc.demCol, m + 1, m) - at(pc.demCol, m - 1, m), at(pc.demRow, m + 1, m) - at(pc.demRow, m - 1, m)) / 2;
    return pcC < 1 && pcR < 1;
}

/// The extent of the finite post coordinates of pixels [from, to): lo/hi of columns and rows,
/// in eight lanes with selects, which GCC vectorises (an `if (!finite) continue` and a running
/// std::min it does not; the least and greatest values are the same in any order).
SARSNAP_VECTOR_CLONES [[gnu::noinline]] void finiteExtent(const double* __restrict col, const double* __restrict row, std::size_t from,
                                                          std::size_t to, double& cLo, double& cHi, double& rLo, double& rHi)
{
    constexpr int kLanes = 8;
    constexpr double kFinite = std::numeric_limits<double>::max();
    double c0[kLanes], c1[kLanes], r0[kLanes], r1[kLanes];
    for (int j = 0; j < kLanes; ++j) {
        c0[j] = r0[j] = 1e300;
        c1[j] = r1[j] = -1e300;
    }
    auto take = [&](std::size_t i, int j) {
        const double c = col[i], r = row[i];
        const bool ok = std::abs(c) <= kFinite && std::abs(r) <= kFinite; // NaN and inf fail
        c0[j] = ok && c < c0[j] ? c : c0[j];
        c1[j] = ok && c > c1[j] ? c : c1[j];
        r0[j] = ok && r < r0[j] ? r : r0[j];
        r1[j] = ok && r > r1[j] ? r : r1[j];
    };
    std::size_t i = from;
    for (; i + kLanes <= to; i += kLanes)
        for (int j = 0; j < kLanes; ++j) take(i + j, j);
    for (int j = 0; i < to; ++i, ++j) take(i, j);
    for (int j = 0; j < kLanes; ++j) {
        cLo = std::min(cLo, c0[j]);
        cHi = std::max(cHi, c1[j]);
        rLo = std::min(rLo, r0[j]);
        rHi = std::max(rHi, r1[j]);
    }
}

/// The plan view's terrain for one row of pixels, in loops without calls or branches that the
/// compiler vectorises (gathers of the four posts; checked with -fopt-info-vec): the bilinear
/// elevation inside the DEM window and, with the smooth normals, the post gradients bilinear to
/// the pixel, then the chain rule through the pixel -> post mapping. Operation for operation the
/// per-pixel code it replaced (DemWindow::bilinear's weights, PlanView::terrainSlope's rule): the
/// same values. Pixels outside the window are computed at post (0, 0) and flagged (inWindow 0):
/// their elevation is the caller's and their slope flat.
struct TerrainRow {
    std::vector<double> elevationM, dzdc, dzdr;
    std::vector<std::uint8_t> inWindow, fallback, fix;
    explicit TerrainRow(int n) : elevationM(n), dzdc(n), dzdr(n), inWindow(n), fallback(n), fix(n), n_(n) {}

    /// With kFallback, `fallbackPost` is 1 at the window's fallback posts and 0 elsewhere, and
    /// fallback[c] says whether a post with a weight above 1e-12 is one (DemWindow::bilinear's
    /// flag, from the same weights).
    template <bool kSlope, bool kFallback>
    void bilinear(const double* col, const double* row, const DemWindow& win, const PostGradients* grads, const float* fallbackPost)
    {
        bilinearRow<kSlope, kFallback>(n_, col, row, win.values.data(), kSlope ? grads->dzdc.data() : nullptr,
                                       kSlope ? grads->dzdr.data() : nullptr, fallbackPost, win.width, win.height, win.col0, win.row0,
                                       elevationM.data(), dzdc.data(), dzdr.data(), inWindow.data(), fallback.data());
    }

    // The pointers as restrict parameters: GCC vectorises the gathers only when it can see that
    // they do not alias the stores, which it takes from parameters, not from restrict locals.
    template <bool kSlope, bool kFallback>
    SARSNAP_VECTOR_CLONES static void
    bilinearRow(int n, const double* __restrict col, const double* __restrict row, const float* __restrict v, const float* __restrict gc,
                const float* __restrict gr, const float* __restrict fp, int W, int H, double col0, double row0, double* __restrict e,
                double* __restrict sc, double* __restrict sr, std::uint8_t* __restrict in, std::uint8_t* __restrict fb)
    {
        const int Wm2 = std::max(0, W - 2), Hm2 = std::max(0, H - 2);
        const double wMax = W - 1, hMax = H - 1;
        for (int c = 0; c < n; ++c) {
            const double wc = col[c] - col0, wr = row[c] - row0;
            const bool inside = wc >= 0 && wr >= 0 && wc <= wMax && wr <= hMax;
            const double x = inside ? wc : 0, y = inside ? wr : 0;
            const int c0 = std::min(static_cast<int>(x), Wm2), r0 = std::min(static_cast<int>(y), Hm2);
            const int c1 = std::min(c0 + 1, W - 1), r1 = std::min(r0 + 1, H - 1);
            const double fx = x - c0, fy = y - r0;
            const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
            const int i00 = r0 * W + c0, i10 = r0 * W + c1, i01 = r1 * W + c0, i11 = r1 * W + c1;
            e[c] = w00 * static_cast<double>(v[i00]) + w10 * static_cast<double>(v[i10]) + w01 * static_cast<double>(v[i01]) +
                   w11 * static_cast<double>(v[i11]);
            in[c] = inside ? 1 : 0;
            if constexpr (kSlope) {
                sc[c] = w00 * gc[i00] + w10 * gc[i10] + w01 * gc[i01] + w11 * gc[i11];
                sr[c] = w00 * gr[i00] + w10 * gr[i10] + w01 * gr[i01] + w11 * gr[i11];
            }
            if constexpr (kFallback) {
                const bool f = ((fp[i00] > 0) & (w00 > 1e-12)) | ((fp[i10] > 0) & (w10 > 1e-12)) | ((fp[i01] > 0) & (w01 > 1e-12)) |
                               ((fp[i11] > 0) & (w11 > 1e-12));
                fb[c] = f ? 1 : 0;
            }
        }
    }

    /// A row's elevation, fallback and sea flags where the pixel is off the DEM (the fallback
    /// elevation, flagged) or is the common case (on the DEM, inside the window, not at sea level
    /// under the sea rule: the bilinear elevation, its posts' fallback flag `postFb`, not sea).
    /// fix[c] marks the pixels the caller must finish: every pixel when `all` (a mesh surface),
    /// outside the window, and pixels at sea level under the sea rule.
    /// Returns whether any is marked. The same values as the per-pixel rules, in a loop without
    /// branches that the compiler vectorises.
    SARSNAP_VECTOR_CLONES static bool commonPixels(int n, const double* __restrict col, const double* __restrict row,
                                                   const double* __restrict e, const std::uint8_t* __restrict in,
                                                   const std::uint8_t* __restrict postFb, double demW, double demH, double fallbackM,
                                                   bool all, bool seaRule, float* __restrict elev, std::uint8_t* __restrict fb,
                                                   std::uint8_t* __restrict sea, std::uint8_t* __restrict fix)
    {
        // Bitwise & and |, not && and ||: short-circuits would make loads and stores conditional
        // and keep the loop scalar.
        int marked = 0;
        for (int c = 0; c < n; ++c) {
            const double x = col[c], y = row[c], h = e[c];
            const bool inside = in[c] != 0;
            const bool off = !((x >= -0.5) & (y >= -0.5) & (x <= demW - 0.5) & (y <= demH - 0.5));
            const bool f = all | ((!off) & ((!inside) | (seaRule & (h <= kSeaLevelM))));
            elev[c] = static_cast<float>(off ? fallbackM : h);
            fb[c] = (off | (postFb[c] != 0)) ? 1 : 0;
            sea[c] = 0;
            fix[c] = f ? 1 : 0;
            marked |= f ? 1 : 0;
        }
        return marked > 0;
    }

    /// The slope of row r (rows ru, rd its neighbours, clamped) from bilinear()'s gradients:
    /// the Jacobian of (post col, post row) per metre along x (columns) and y (up the rows) by
    /// central differences of the pixel coordinates (one-sided at the edges), which the lattice
    /// makes locally affine. A neighbour the DEM's CRS cannot place (non-finite): flat.
    SARSNAP_VECTOR_CLONES void slope(const PixelCoordinates& pc, int r, int ru, int rd, double inv2pix, cv::Vec2f* out) const
    {
        const int n = n_;
        const std::size_t o = static_cast<std::size_t>(r) * n, ou = static_cast<std::size_t>(ru) * n, od = static_cast<std::size_t>(rd) * n;
        const double* __restrict colM = &pc.demCol[o];
        const double* __restrict rowM = &pc.demRow[o];
        const double* __restrict colU = &pc.demCol[ou];
        const double* __restrict rowU = &pc.demRow[ou];
        const double* __restrict colD = &pc.demCol[od];
        const double* __restrict rowD = &pc.demRow[od];
        const double* __restrict sc = dzdc.data();
        const double* __restrict sr = dzdr.data();
        const std::uint8_t* __restrict in = inWindow.data();
        float* __restrict s = reinterpret_cast<float*>(out);
        const double yScale = inv2pix * 2 / (rd - ru);
        auto at = [&](int c, int cl, int cr) {
            const double xScale = inv2pix * 2 / (cr - cl);
            const double dcdx = (colM[cr] - colM[cl]) * xScale, drdx = (rowM[cr] - rowM[cl]) * xScale;
            const double dcdy = (colU[c] - colD[c]) * yScale, drdy = (rowU[c] - rowD[c]) * yScale;
            const double sx = sc[c] * dcdx + sr[c] * drdx, sy = sc[c] * dcdy + sr[c] * drdy;
            // |v| <= max is isfinite (false for NaN), in a form that vectorises.
            const bool ok =
                in[c] && std::abs(sx) <= std::numeric_limits<double>::max() && std::abs(sy) <= std::numeric_limits<double>::max();
            s[2 * c] = ok ? static_cast<float>(sx) : 0.0f;
            s[2 * c + 1] = ok ? static_cast<float>(sy) : 0.0f;
        };
        if (n < 2) { // one column (never with smooth normals, which need three): flat
            s[0] = s[1] = 0.0f;
            return;
        }
        at(0, 0, 1);
        for (int c = 1; c < n - 1; ++c) at(c, c - 1, c + 1);
        at(n - 1, n - 2, n - 1);
    }

private:
    int n_;
};

} // namespace

namespace {

inline double smoothStep(double t) { return t * t * (3 - 2 * t); }

/// The noise at a point from its lattice cell (the floors of its coordinates in wavelengths) and
/// its smoothed fractions in the cell: the eight corner values, trilinear.
inline double textureFromCell(std::int64_t ix, std::int64_t iy, std::int64_t iz, double fx, double fy, double fz)
{
    auto lerp = [](double p, double q, double t) { return p + (q - p) * t; };
    const double x00 = lerp(latticeValue(ix, iy, iz), latticeValue(ix + 1, iy, iz), fx);
    const double x10 = lerp(latticeValue(ix, iy + 1, iz), latticeValue(ix + 1, iy + 1, iz), fx);
    const double x01 = lerp(latticeValue(ix, iy, iz + 1), latticeValue(ix + 1, iy, iz + 1), fx);
    const double x11 = lerp(latticeValue(ix, iy + 1, iz + 1), latticeValue(ix + 1, iy + 1, iz + 1), fx);
    return lerp(lerp(x00, x10, fy), lerp(x01, x11, fy), fz);
}

/// The texture of one row of pixels in one loop without calls or branches, which the compiler
/// vectorises (checked with -fopt-info-vec: eight pixels at a time with AVX-512, the eight corner
/// hashes included). Operation for operation textureNoise: the same values. Fill x, y, z (ECEF,
/// metres) and wavelengthM for the row's pixels, then row(n): noise[c] for every pixel (pixels
/// not filled keep an earlier row's inputs or the initial ones: computed, unused).
struct TextureRow {
    std::vector<double> x, y, z, wavelengthM, noise;
    explicit TextureRow(int n) : x(n), y(n), z(n), wavelengthM(n, 1.0), noise(n) {}
    void row(int n) { noiseRow(n, x.data(), y.data(), z.data(), wavelengthM.data(), noise.data()); }

private:
    // Restrict parameters: the buffers do not overlap, which GCC takes from parameters only.
    SARSNAP_VECTOR_CLONES static void noiseRow(int n, const double* __restrict px, const double* __restrict py, const double* __restrict pz,
                                               const double* __restrict w, double* __restrict out)
    {
        for (int c = 0; c < n; ++c) {
            const double xs = px[c] / w[c], ys = py[c] / w[c], zs = pz[c] / w[c];
            const double a = std::floor(xs), b = std::floor(ys), d = std::floor(zs);
            out[c] = textureFromCell(static_cast<std::int64_t>(a), static_cast<std::int64_t>(b), static_cast<std::int64_t>(d),
                                     smoothStep(xs - a), smoothStep(ys - b), smoothStep(zs - d));
        }
    }
};

} // namespace

double textureNoise(double x, double y, double z, double wavelengthM)
{
    x /= wavelengthM;
    y /= wavelengthM;
    z /= wavelengthM;
    const double fx0 = std::floor(x), fy0 = std::floor(y), fz0 = std::floor(z);
    return textureFromCell(static_cast<std::int64_t>(fx0), static_cast<std::int64_t>(fy0), static_cast<std::int64_t>(fz0),
                           smoothStep(x - fx0), smoothStep(y - fy0), smoothStep(z - fz0));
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
cv::Mat rasteriseFeatures(const Scene& scene, const PatchGeometry& g, int n, const PlanViewSource& source, ProgressBand& band, int& drawn,
                          int& culled)
{
    const double scale = static_cast<double>(g.grid()) / n;
    // Features: cull by bounding box, then rasterise in priority order into a feature-id layer.
    std::array<double, 4> box{1e9, 1e9, -1e9, -1e9}; // relative west, south, relative east, north
    const double lonC = g.request().center.lonDeg;
    for (double fr : {0.0, 0.5, 1.0})
        for (double fc : {0.0, 0.5, 1.0}) {
            const LatLon p = g.pixelToLatLon(fr * g.grid(), fc * g.grid());
            box[0] = std::min(box[0], wrap180(p.lonDeg - lonC));
            box[2] = std::max(box[2], wrap180(p.lonDeg - lonC));
            box[1] = std::min(box[1], p.latDeg);
            box[3] = std::max(box[3], p.latDeg);
        }
    const bool polar = std::abs(g.request().center.latDeg) > 88.0;
    std::vector<int> order;
    for (std::size_t i = 0; i < scene.features().size(); ++i) {
        if (source.visualFeaturesOnly && scene.features()[i].sarOnly) continue; // not in the visual database
        if (mayIntersect(scene.features()[i], box, lonC, polar)) order.push_back(static_cast<int>(i));
        else ++culled;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scene.features()[a].priority < scene.features()[b].priority; });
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

/// What the attribute loop needs of each material, one array a field (the same values as the
/// MaterialTable lookups), so the loop gathers them by material index.
struct MaterialLooks {
    std::vector<double> reflectivity8, amplitude, wavelengthM; // amplitude 0: untextured
    std::vector<int> reflIndex, water;                         // int, not bytes: gathered (AVX-512 has no byte gather)
    MaterialLooks(const MaterialTable& mats, bool texture, std::string scenePath) : scenePath_(std::move(scenePath))
    {
        for (const Material& m : mats.materials()) {
            const bool textured = texture && m.textureAmplitude > 0;
            reflectivity8.push_back(static_cast<double>(mats.reflectivity8(m.reflectivityIndex)));
            amplitude.push_back(textured ? m.textureAmplitude : 0.0);
            wavelengthM.push_back(textured ? m.textureWavelengthM : 1.0);
            reflIndex.push_back(static_cast<std::uint8_t>(m.reflectivityIndex)); // as the layer stores it
            water.push_back(m.water ? 1 : 0);
        }
    }
    int checked(int material) const
    {
        if (material < 0 || static_cast<std::size_t>(material) >= reflIndex.size())
            throw InputError(scenePath_ + ": material index " + std::to_string(material) + " is not in the scene's material table (" +
                             std::to_string(reflIndex.size()) + " materials)");
        return material;
    }

private:
    std::string scenePath_; ///< for the error
};

/// One row's per-pixel attributes in loops without branches that the compiler vectorises
/// (gathers by feature id and by material index).
struct AttributeRow {
    std::vector<int> material;
    std::vector<double> heightM, value, amplitude;
    explicit AttributeRow(int n) : material(n), heightM(n), value(n), amplitude(n) {}

    /// Material and height: the feature's where one is drawn (id > 0), else the sea material
    /// where the sea rule holds, else the default material at height 0.
    // Not inlined: inlined into the row loop, GCC turns the gathers into masked ones it cannot
    // vectorise (GCC 12).
    SARSNAP_VECTOR_CLONES [[gnu::noinline]] static void materials(int n, const int* __restrict ids, const std::uint8_t* __restrict sea,
                                                                  const int* __restrict featureMat, const double* __restrict featureH,
                                                                  int defaultMat, int seaMat, int* __restrict mat, double* __restrict h)
    {
        for (int c = 0; c < n; ++c) {
            const int id = ids[c];
            const int fm = featureMat[id];
            const double fh = featureH[id];
            const int bare = sea[c] ? seaMat : defaultMat;
            mat[c] = id > 0 ? fm : bare;
            h[c] = id > 0 ? fh : 0.0;
        }
    }

    /// The layers of the row from its materials and heights, and the texture's inputs (ECEF of
    /// every pixel, the material's wavelength). Returns whether any pixel is textured.
    bool looksOf(int n, const MaterialLooks& looks, const int* ids, const std::uint8_t* sea, const float* ecef,
                 const std::array<double, 3>& origin, float* height, std::uint16_t* matOut, std::uint8_t* index, std::uint8_t* water,
                 TextureRow& texture)
    {
        narrowRow(n, material.data(), ids, sea, looks.reflIndex.data(), looks.water.data(), matOut, index, water);
        return wideRow(n, material.data(), heightM.data(), ecef, origin[0], origin[1], origin[2], looks.reflectivity8.data(),
                       looks.amplitude.data(), looks.wavelengthM.data(), height, value.data(), amplitude.data(), texture.x.data(),
                       texture.y.data(), texture.z.data(), texture.wavelengthM.data());
    }

private:
    // Two loops, by the width of what they gather: in one loop, bytes set the vector length and
    // GCC 12 finds no gather of doubles that long. Not inlined: see materials().
    SARSNAP_VECTOR_CLONES [[gnu::noinline]] static bool
    wideRow(int n, const int* __restrict mat, const double* __restrict h, const float* __restrict ecef, double ox, double oy, double oz,
            const double* __restrict lRefl, const double* __restrict lAmp, const double* __restrict lWl, float* __restrict height,
            double* __restrict value, double* __restrict amplitude, double* __restrict tx, double* __restrict ty, double* __restrict tz,
            double* __restrict tw)
    {
        int textured = 0;
        for (int c = 0; c < n; ++c) {
            const int m = mat[c];
            const double amp = lAmp[m];
            value[c] = lRefl[m];
            amplitude[c] = amp;
            tx[c] = ox + ecef[3 * c];
            ty[c] = oy + ecef[3 * c + 1];
            tz[c] = oz + ecef[3 * c + 2];
            tw[c] = lWl[m];
            textured |= amp > 0 ? 1 : 0;
            height[c] = static_cast<float>(h[c]);
        }
        return textured != 0;
    }
    SARSNAP_VECTOR_CLONES [[gnu::noinline]] static void narrowRow(int n, const int* __restrict mat, const int* __restrict ids,
                                                                  const std::uint8_t* __restrict sea, const int* __restrict lIndex,
                                                                  const int* __restrict lWater, std::uint16_t* __restrict matOut,
                                                                  std::uint8_t* __restrict index, std::uint8_t* __restrict water)
    {
        for (int c = 0; c < n; ++c) {
            const int m = mat[c];
            const int w = lWater[m], ix = lIndex[m];
            matOut[c] = static_cast<std::uint16_t>(m);
            index[c] = static_cast<std::uint8_t>(ix);
            water[c] = (w | ((ids[c] == 0) & (sea[c] != 0))) ? 1 : 0;
        }
    }
};

/// The plan view sampled at the centres of an n x n grid over the patch.
PlanView buildAt(const Scene& scene, const PatchGeometry& g, const PlanViewParams& params, int n, ProgressBand& band,
                 const PlanViewSource& source)
{
    // A cancelled band stops the row loops early; the throw happens here, outside parallel_for_.
    auto stopIfCancelled = [&] {
        if (band.stopped()) throw Cancelled();
    };
    const double scale = static_cast<double>(g.grid()) / n;
    const Dem& dem = demForPatch(scene, g);
    const MaterialTable& mats = scene.materials();
    PixelCoordinates pc = pixelCoordinates(g, dem, n, &band, source.latticeToleranceScale);

    PlanView pv;
    pv.exactLatticeCells = pc.exactCells;

    // Terrain: a dense window of posts covering the patch, then bilinear per pixel.
    // The extent of the post coordinates, over the rows in parallel (not a serial pass over the
    // 16 MB of a 1024 grid's coordinates while the other core waits).
    double cmin = 1e300, cmax = -1e300, rmin = 1e300, rmax = -1e300;
    {
        std::mutex m;
        cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
            double lc0 = 1e300, lc1 = -1e300, lr0 = 1e300, lr1 = -1e300;
            finiteExtent(pc.demCol.data(), pc.demRow.data(), static_cast<std::size_t>(rows.start) * n,
                         static_cast<std::size_t>(rows.end) * n, lc0, lc1, lr0, lr1);
            std::lock_guard lock(m);
            cmin = std::min(cmin, lc0);
            cmax = std::max(cmax, lc1);
            rmin = std::min(rmin, lr0);
            rmax = std::max(rmax, lr1);
        });
    }
    const int c0 = static_cast<int>(std::floor(std::max(cmin, -2.0))) - 1, r0 = static_cast<int>(std::floor(std::max(rmin, -2.0))) - 1;
    const int c1 = static_cast<int>(std::ceil(std::min(cmax, dem.width() + 1.0))) + 2;
    const int r1 = static_cast<int>(std::ceil(std::min(rmax, dem.height() + 1.0))) + 2;
    DemWindow win = readDemWindow(dem, c0, r0, std::max(1, c1 - c0), std::max(1, r1 - r0));

    cv::Mat elev(n, n, CV_32F), fallback(n, n, CV_8U), sea(n, n, CV_8U);
    // The terrain's slope comes with the elevation, in the same pass (see PlanView::terrainSlope):
    // both are bilinear over the same four posts with the same weights.
    const bool withSlope = params.smoothNormals && n == g.grid() && !source.mesh && pixelsFinerThanPosts(pc);
    const PostGradients grads = withSlope ? postGradients(win) : PostGradients{};
    if (withSlope) pv.terrainSlope.create(n, n, CV_32FC2);
    // A cancel frees these off this thread (base/ReleaseOnUnwind.h: the stop waited for it).
    const ReleaseOnUnwind releaseFirst(pc, win, elev, fallback, sea, pv);
    const double inv2pix = 1.0 / (2 * g.pixelSizeM() * scale);
    const bool seaRule = scene.terrainOptions().seaRule;
    const double demW = dem.width(), demH = dem.height(), fallbackM = dem.voidPolicy().fallbackElevationM;
    const bool anyFallbackPost = std::find(win.state.begin(), win.state.end(), PostState::Fallback) != win.state.end();
    // The window's fallback posts as floats (1: fallback), for TerrainRow's gathers.
    std::vector<float> fallbackPost;
    if (anyFallbackPost)
        for (PostState st : win.state) fallbackPost.push_back(st == PostState::Fallback ? 1.0f : 0.0f);
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        TerrainRow terrain(n);
        for (int r = rows.start; r < rows.end; ++r) {
            if (!band.advance()) return;
            const double* colRow = &pc.demCol[static_cast<std::size_t>(r) * n];
            const double* rowRow = &pc.demRow[static_cast<std::size_t>(r) * n];
            const PostGradients* gr = withSlope ? &grads : nullptr;
            if (anyFallbackPost) {
                if (withSlope) terrain.bilinear<true, true>(colRow, rowRow, win, gr, fallbackPost.data());
                else terrain.bilinear<false, true>(colRow, rowRow, win, gr, fallbackPost.data());
            } else {
                std::fill(terrain.fallback.begin(), terrain.fallback.end(), std::uint8_t{0});
                if (withSlope) terrain.bilinear<true, false>(colRow, rowRow, win, gr, nullptr);
                else terrain.bilinear<false, false>(colRow, rowRow, win, gr, nullptr);
            }
            float* elevRow = elev.ptr<float>(r);
            std::uint8_t* fbRow = fallback.ptr<std::uint8_t>(r);
            std::uint8_t* seaRow = sea.ptr<std::uint8_t>(r);
            // The common pixel (on the DEM, inside the window, not at sea level) in a loop the
            // compiler vectorises; the rest are marked for the loop after it, which applies every
            // rule.
            const bool anyFix = TerrainRow::commonPixels(n, colRow, rowRow, terrain.elevationM.data(), terrain.inWindow.data(),
                                                         terrain.fallback.data(), demW, demH, fallbackM, source.mesh != nullptr, seaRule,
                                                         elevRow, fbRow, seaRow, terrain.fix.data());
            for (int c = 0; anyFix && c < n; ++c) {
                if (!terrain.fix[c]) continue;
                const double col = colRow[c], row = rowRow[c];
                bool fb = false;
                const bool off = !(col >= -0.5 && row >= -0.5 && col <= demW - 0.5 && row <= demH - 0.5);
                double h = fallbackM;
                if (off) fb = true;
                else if (!terrain.inWindow[c]) h = win.bilinear(col, row, fb); // not reached: the window covers the patch
                else {
                    h = terrain.elevationM[c];
                    fb = terrain.fallback[c] != 0;
                }
                if (source.mesh) {
                    // Correlated mode: the visual database's polygonal surface at the pixel centre.
                    double x = 0, y = 0;
                    g.pixelToXY((r + 0.5) * scale, (c + 0.5) * scale, x, y);
                    h = source.mesh->elevationAt(x, y);
                }
                elevRow[c] = static_cast<float>(h);
                fbRow[c] = fb ? 1 : 0;
                // The sea rule: a pixel is sea where one of its four posts is sea and the bilinear
                // terrain is at sea level, so the coast follows the interpolated 0 m contour
                // instead of the posts' staircase.
                bool isSea = false;
                if (seaRule && !off && h <= kSeaLevelM) {
                    const double fc = std::floor(col), fr = std::floor(row);
                    isSea = dem.isSeaAtPost(fc, fr) || dem.isSeaAtPost(fc + 1, fr) || dem.isSeaAtPost(fc, fr + 1) ||
                            dem.isSeaAtPost(fc + 1, fr + 1);
                }
                seaRow[c] = isSea ? 1 : 0;
            }
            if (withSlope) {
                const int ru = std::max(r - 1, 0), rd = std::min(r + 1, n - 1);
                terrain.slope(pc, r, ru, rd, inv2pix, pv.terrainSlope.ptr<cv::Vec2f>(r));
            }
        }
    });
    stopIfCancelled();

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
    const MaterialLooks looks(mats, params.texture, scene.sourcePath().empty() ? std::string("the scene") : scene.sourcePath());
    // Each feature's material and height by its id in the feature layer (id 0: none drawn), so
    // the row loop gathers them without a branch. A material outside the table is refused here
    // (the scene loader checks them; this keeps the gathers in bounds whatever it let through).
    const std::vector<Feature>& features = scene.features();
    std::vector<int> featureMaterial(features.size() + 1, 0);
    std::vector<double> featureHeight(features.size() + 1, 0.0);
    for (std::size_t i = 0; i < features.size(); ++i) {
        featureMaterial[i + 1] = looks.checked(features[i].material);
        featureHeight[i + 1] = features[i].heightM;
    }
    const int defaultMat = looks.checked(mats.defaultMaterial()), seaMat = looks.checked(mats.seaMaterial());
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& rows) {
        TextureRow texture(n);
        AttributeRow attributes(n);
        for (int r = rows.start; r < rows.end; ++r) {
            if (!band.advance()) return;
            const int* idRow = ids.ptr<int>(r);
            const std::uint8_t* seaRow = sea.ptr<std::uint8_t>(r);
            // Feature where drawn, else the sea rule, else the default material; then, with land
            // cover, its cells where no feature is drawn.
            AttributeRow::materials(n, idRow, seaRow, featureMaterial.data(), featureHeight.data(), defaultMat, seaMat,
                                    attributes.material.data(), attributes.heightM.data());
            if (useLandCover)
                for (int c = 0; c < n; ++c) {
                    if (idRow[c] > 0) continue;
                    const LandCover::Cell lc = scene.landCover(g.pixelToLatLon((r + 0.5) * scale, (c + 0.5) * scale));
                    if (lc.material >= 0) {
                        attributes.material[c] = looks.checked(lc.material);
                        attributes.heightM[c] = lc.heightM;
                    }
                }
            const bool anyTexture =
                attributes.looksOf(n, looks, idRow, seaRow, pc.ecef[static_cast<std::size_t>(r) * n].data(), origin, height.ptr<float>(r),
                                   material.ptr<std::uint16_t>(r), index.ptr<std::uint8_t>(r), water.ptr<std::uint8_t>(r), texture);
            if (anyTexture) texture.row(n);
            float* reflRow = refl.ptr<float>(r);
            for (int c = 0; c < n; ++c) {
                double v = attributes.value[c];
                if (attributes.amplitude[c] > 0) v *= 1.0 + attributes.amplitude[c] * texture.noise[c];
                reflRow[c] = static_cast<float>(std::clamp(v, 0.0, 255.0));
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
    double hmin = 0, hmax = 0;
    cv::minMaxLoc(pv.height, &hmin, &hmax);
    pv.any3d = hmax > 0;
    pv.noHeight = hmin == 0 && hmax == 0;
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
