#include "scene/Dem.h"

#include "base/Error.h"
#include "base/Units.h"
#include "scene/Bilinear.h"
#include "scene/GdalOpen.h"
#include "scene/VoidFill.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <list>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace sarsnap::core {

namespace {

/// Stored value -> metres: the band's scale and offset, times the foot when the band's unit is
/// feet (international or US survey). Dem::open and scanDem both read values through this.
struct ValueToMetres {
    double scale = 1.0, offset = 0.0;
};
ValueToMetres valueToMetres(GDALRasterBand& band)
{
    ValueToMetres v;
    int ok = 0;
    v.scale = band.GetScale(&ok);
    if (!ok) v.scale = 1.0;
    v.offset = band.GetOffset(&ok);
    if (!ok) v.offset = 0.0;
    const std::string unit = band.GetUnitType() ? band.GetUnitType() : "";
    double metresPerUnit = 1.0;
    if (unit == "ft" || unit == "foot" || unit == "feet") metresPerUnit = kMetresPerFt;
    if (unit == "US survey foot" || unit == "ftUS" || unit == "us-ft") metresPerUnit = 1200.0 / 3937.0;
    v.scale *= metresPerUnit;
    v.offset *= metresPerUnit;
    return v;
}

constexpr int kBlockPosts = 256; // posts per block side (a 3" DEM block is 12.8 arc-minutes)

bool isVoidValue(double v, bool hasNoData, double noData)
{
    if (!std::isfinite(v)) return true;
    if (hasNoData && v == noData) return true;
    // DTED and SRTM mark voids with -32767/-32768 even when a file forgets to declare nodata.
    return v <= -32767.0;
}

} // namespace

/// One cached block of void-handled posts (clipped at the raster edge).
struct DemBlockData {
    std::vector<float> values; // kBlockPosts^2 (clipped at the raster edge), void-handled
    std::vector<PostState> state;
    int x0 = 0, y0 = 0, w = 0, h = 0;
    bool anyFallback = false;        // a fallback post in the block
    std::vector<float> fallbackPost; // with one: 1 at fallback posts, else 0 (DemSampler::atMany gathers it)
};

struct Dem::Impl {
    GDALDatasetUniquePtr ds;
    GDALRasterBand* band = nullptr;
    bool hasNoData = false;
    double noData = 0.0;
    double valueScale = 1.0, valueOffset = 0.0; // raw -> metres
    std::array<double, 6> invGt{};
    std::unique_ptr<OGRCoordinateTransformation> toDem;   // WGS84 lon/lat -> DEM CRS (null: identity)
    std::unique_ptr<OGRCoordinateTransformation> fromDem; // DEM CRS -> WGS84 lon/lat
    bool lonWraps = false;                                // geographic DEM: try lon +-360

    // Block cache (LRU), guarded by `mutex` together with the GDAL dataset and transforms,
    // neither of which is thread-safe.
    mutable std::mutex mutex;
    std::list<std::int64_t> lru;
    std::unordered_map<std::int64_t, std::pair<std::shared_ptr<DemBlockData>, std::list<std::int64_t>::iterator>> blocks;
    std::shared_ptr<const DemBlockData> acquire(int bx, int by); // caller holds mutex
    std::size_t maxBlocks = 64;
    DemStats stats;

    // Maximum elevation per coarse cell (see maxElevationAlong).
    std::vector<float> maxGrid;
    int maxW = 0, maxH = 0, maxCellPosts = 1;

    // Sea-rule mask on an overview grid.
    std::vector<std::uint8_t> sea;
    int seaW = 0, seaH = 0;
    double seaStepX = 1.0, seaStepY = 1.0; // full-resolution posts per overview post

    const Dem* owner = nullptr;

    double toMetres(double raw) const { return raw * valueScale + valueOffset; }

    std::shared_ptr<DemBlockData> readBlock(int bx, int by);
    const DemBlockData& block(int bx, int by); // caller holds mutex
    float postLocked(int col, int row, PostState* st);
    bool toPostLocked(double lon, double lat, double& col, double& row) const;
};

std::shared_ptr<DemBlockData> Dem::Impl::readBlock(int bx, int by)
{
    const VoidPolicy& pol = owner->policy_;
    const int W = owner->width_, H = owner->height_;
    auto b = std::make_shared<DemBlockData>();
    b->x0 = bx * kBlockPosts;
    b->y0 = by * kBlockPosts;
    b->w = std::min(kBlockPosts, W - b->x0);
    b->h = std::min(kBlockPosts, H - b->y0);
    // Read the block with a halo wide enough to tell a small void from a large one.
    const int halo = std::max(1, pol.maxFillSpanPosts);
    const int wx0 = std::max(0, b->x0 - halo), wy0 = std::max(0, b->y0 - halo);
    const int wx1 = std::min(W, b->x0 + b->w + halo), wy1 = std::min(H, b->y0 + b->h + halo);
    const int ww = wx1 - wx0, wh = wy1 - wy0;
    std::vector<double> raw(static_cast<std::size_t>(ww) * wh);
    if (band->RasterIO(GF_Read, wx0, wy0, ww, wh, raw.data(), ww, wh, GDT_Float64, 0, 0) != CE_None)
        throw InputError(
            describe(owner->path_, "",
                     "GDAL read failed at posts (" + std::to_string(wx0) + ", " + std::to_string(wy0) + "): " + CPLGetLastErrorMsg()));
    std::vector<float> values(raw.size());
    std::vector<std::uint8_t> isVoid(raw.size());
    bool anyVoid = false;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        isVoid[i] = isVoidValue(raw[i], hasNoData, noData);
        anyVoid |= isVoid[i] != 0;
        values[i] = isVoid[i] ? 0.0f : static_cast<float>(toMetres(raw[i]));
    }
    std::vector<PostState> state(raw.size(), PostState::Valid);
    if (anyVoid) {
        unsigned open = 0;
        if (wx0 > 0) open |= 1u;
        if (wx1 < W) open |= 2u;
        if (wy0 > 0) open |= 4u;
        if (wy1 < H) open |= 8u;
        fillVoids(values, isVoid, ww, wh, pol, open, state);
    }
    b->values.resize(static_cast<std::size_t>(b->w) * b->h);
    b->state.resize(b->values.size());
    for (int y = 0; y < b->h; ++y)
        for (int x = 0; x < b->w; ++x) {
            const std::size_t src = static_cast<std::size_t>(y + b->y0 - wy0) * ww + (x + b->x0 - wx0);
            const std::size_t dst = static_cast<std::size_t>(y) * b->w + x;
            b->values[dst] = values[src];
            b->state[dst] = state[src];
            if (state[src] == PostState::Filled) ++stats.filledVoidPosts;
            if (state[src] == PostState::Fallback) {
                ++stats.fallbackVoidPosts;
                b->anyFallback = true;
            }
        }
    if (b->anyFallback) {
        b->fallbackPost.resize(b->state.size());
        for (std::size_t i = 0; i < b->state.size(); ++i) b->fallbackPost[i] = b->state[i] == PostState::Fallback ? 1.0f : 0.0f;
    }
    ++stats.blocksRead;
    return b;
}

const DemBlockData& Dem::Impl::block(int bx, int by)
{
    const std::int64_t key = (static_cast<std::int64_t>(by) << 32) | static_cast<std::uint32_t>(bx);
    auto it = blocks.find(key);
    if (it != blocks.end()) {
        ++stats.blockHits;
        lru.splice(lru.begin(), lru, it->second.second);
        return *it->second.first;
    }
    auto b = readBlock(bx, by);
    lru.push_front(key);
    blocks.emplace(key, std::make_pair(b, lru.begin()));
    while (blocks.size() > maxBlocks) {
        blocks.erase(lru.back());
        lru.pop_back();
    }
    return *blocks.at(key).first;
}

std::shared_ptr<const DemBlockData> Dem::Impl::acquire(int bx, int by)
{
    block(bx, by);
    const std::int64_t key = (static_cast<std::int64_t>(by) << 32) | static_cast<std::uint32_t>(bx);
    return blocks.at(key).first;
}

float Dem::Impl::postLocked(int col, int row, PostState* st)
{
    col = std::clamp(col, 0, owner->width_ - 1);
    row = std::clamp(row, 0, owner->height_ - 1);
    const DemBlockData& b = block(col / kBlockPosts, row / kBlockPosts);
    const std::size_t i = static_cast<std::size_t>(row - b.y0) * b.w + (col - b.x0);
    if (st) *st = b.state[i];
    return b.values[i];
}

bool Dem::Impl::toPostLocked(double lon, double lat, double& col, double& row) const
{
    double x = lon, y = lat;
    if (toDem && !toDem->Transform(1, &x, &y)) return false;
    auto apply = [&](double xx) {
        // GDAL geotransforms address pixel corners; post centres sit at +0.5.
        col = invGt[0] + invGt[1] * xx + invGt[2] * y - 0.5;
        row = invGt[3] + invGt[4] * xx + invGt[5] * y - 0.5;
    };
    apply(x);
    if (lonWraps && (col < -0.5 || col > owner->width_ - 0.5)) {
        for (double shift : {360.0, -360.0}) {
            double c = col, r = row;
            apply(x + shift);
            if (col >= -0.5 && col <= owner->width_ - 0.5) return true;
            col = c;
            row = r;
        }
    }
    return true;
}

std::shared_ptr<Dem> Dem::open(const std::string& path, const VoidPolicy& policy, std::size_t cacheBytes)
{
    GDALAllRegister();
    if (policy.maxFillSpanPosts < 0)
        throw InputError(describe(path, "maxFillSpanPosts", "must be >= 0, got " + std::to_string(policy.maxFillSpanPosts)));
    std::shared_ptr<Dem> dem(new Dem());
    dem->impl_ = std::make_unique<Impl>();
    Impl& im = *dem->impl_;
    im.owner = dem.get();
    dem->path_ = path;
    dem->policy_ = policy;
    CPLErrorReset();
    im.ds.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!im.ds) throwOpenError(path, path, "a raster DEM");
    if (im.ds->GetRasterCount() < 1) throw InputError(describe(path, "", "has no raster band"));
    dem->driver_ = im.ds->GetDriverName();
    dem->width_ = im.ds->GetRasterXSize();
    dem->height_ = im.ds->GetRasterYSize();
    if (dem->width_ < 2 || dem->height_ < 2)
        throw InputError(
            describe(path, "",
                     "raster is " + std::to_string(dem->width_) + "x" + std::to_string(dem->height_) + " posts; a DEM needs at least 2x2"));
    im.band = im.ds->GetRasterBand(1);
    int ok = 0;
    im.noData = im.band->GetNoDataValue(&ok);
    im.hasNoData = ok != 0;
    const ValueToMetres v = valueToMetres(*im.band);
    im.valueScale = v.scale;
    im.valueOffset = v.offset;

    if (im.ds->GetGeoTransform(dem->gt_.data()) != CE_None)
        throw InputError(describe(path, "geotransform", "the raster has no georeference"));
    if (!GDALInvGeoTransform(dem->gt_.data(), im.invGt.data())) throw InputError(describe(path, "geotransform", "is not invertible"));
    const OGRSpatialReference* srs = im.ds->GetSpatialRef();
    if (!srs) throw InputError(describe(path, "CRS", "the raster has no coordinate reference system"));
    char* wkt = nullptr;
    srs->exportToWkt(&wkt);
    dem->crsWkt_ = wkt ? wkt : "";
    CPLFree(wkt);
    dem->geographic_ = srs->IsGeographic();
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference demSrs(*srs);
    demSrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (!(dem->geographic_ && demSrs.IsSameGeogCS(&wgs84))) {
        im.toDem.reset(OGRCreateCoordinateTransformation(&wgs84, &demSrs));
        im.fromDem.reset(OGRCreateCoordinateTransformation(&demSrs, &wgs84));
        if (!im.toDem || !im.fromDem) throw InputError(describe(path, "CRS", "no transformation to WGS84 is available"));
    }
    im.lonWraps = dem->geographic_;
    const std::size_t blockBytes = kBlockPosts * kBlockPosts * (sizeof(float) + sizeof(PostState));
    im.maxBlocks = std::max<std::size_t>(16, cacheBytes / blockBytes);

    // Outline in WGS84 and post spacing in metres.
    double west = 1e9, south = 1e9, east = -1e9, north = -1e9;
    for (int k = 0; k <= 16; ++k) {
        const double t = k / 16.0;
        const double edge[4][2] = {{t * (dem->width_ - 1), 0},
                                   {t * (dem->width_ - 1), dem->height_ - 1.0},
                                   {0, t * (dem->height_ - 1)},
                                   {dem->width_ - 1.0, t * (dem->height_ - 1)}};
        for (const auto& e : edge) {
            const LatLon p = dem->fromPost(e[0], e[1]);
            west = std::min(west, p.lonDeg);
            east = std::max(east, p.lonDeg);
            south = std::min(south, p.latDeg);
            north = std::max(north, p.latDeg);
        }
    }
    dem->bounds_ = {west, south, east, north};
    {
        const double cx = dem->width_ / 2.0, cy = dem->height_ / 2.0;
        const LatLon c = dem->fromPost(cx, cy), ex = dem->fromPost(cx + 1, cy), ey = dem->fromPost(cx, cy + 1);
        dem->postSpacingM_ = std::min(geodesicInverse(c, ex).distanceM, geodesicInverse(c, ey).distanceM);
    }

    // Overview read: all-void check, elevation range, sea-rule mask.
    const int step = std::max(1, (std::max(dem->width_, dem->height_) + kSeaMaskMaxPosts - 1) / kSeaMaskMaxPosts);
    im.seaW = (dem->width_ + step - 1) / step;
    im.seaH = (dem->height_ + step - 1) / step;
    im.seaStepX = static_cast<double>(dem->width_) / im.seaW;
    im.seaStepY = static_cast<double>(dem->height_) / im.seaH;
    std::vector<double> ov(static_cast<std::size_t>(im.seaW) * im.seaH);
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_NearestNeighbour;
    if (im.band->RasterIO(GF_Read, 0, 0, dem->width_, dem->height_, ov.data(), im.seaW, im.seaH, GDT_Float64, 0, 0, &extra) != CE_None)
        throw InputError(describe(path, "", std::string("cannot read elevations (file truncated or corrupt?): ") + CPLGetLastErrorMsg()));
    std::int64_t valid = 0;
    double mn = 1e300, mx = -1e300;
    std::vector<std::uint8_t> low(ov.size());
    for (std::size_t i = 0; i < ov.size(); ++i) {
        if (isVoidValue(ov[i], im.hasNoData, im.noData)) {
            low[i] = policy.fallbackElevationM <= 0.0;
            continue;
        }
        const double m = im.toMetres(ov[i]);
        ++valid;
        mn = std::min(mn, m);
        mx = std::max(mx, m);
        low[i] = m <= 0.0;
    }
    if (valid == 0) throw InputError(describe(path, "", "the DEM holds no valid elevation (every post is void)"));
    dem->overviewMin_ = mn;
    dem->overviewMax_ = mx;
    // Maximum elevation per cell of 32 x 32 overview posts, for bounding what lies along a ray
    // (exact where the overview is the full raster; decimated overviews get a generous margin).
    {
        constexpr int kCell = 32;
        const float margin = step == 1 ? 0.0f : 1000.0f;
        im.maxW = (im.seaW + kCell - 1) / kCell;
        im.maxH = (im.seaH + kCell - 1) / kCell;
        im.maxCellPosts = kCell * step;
        im.maxGrid.assign(static_cast<std::size_t>(im.maxW) * im.maxH, static_cast<float>(policy.fallbackElevationM));
        for (int y = 0; y < im.seaH; ++y)
            for (int x = 0; x < im.seaW; ++x) {
                const double v = ov[static_cast<std::size_t>(y) * im.seaW + x];
                const double m = isVoidValue(v, im.hasNoData, im.noData) ? policy.fallbackElevationM : im.toMetres(v);
                float& cell = im.maxGrid[static_cast<std::size_t>(y / kCell) * im.maxW + x / kCell];
                cell = std::max(cell, static_cast<float>(m) + margin);
            }
    }
    // A decimated overview may miss the highest post: bound it generously then.
    dem->maxBound_ = step == 1 ? mx : mx + 1000.0;
    // Flood fill of low posts from the edge: that is the sea.
    im.sea.assign(ov.size(), 0);
    std::deque<int> q;
    auto seed = [&](int x, int y) {
        const int i = y * im.seaW + x;
        if (low[i] && !im.sea[i]) {
            im.sea[i] = 1;
            q.push_back(i);
        }
    };
    for (int x = 0; x < im.seaW; ++x) {
        seed(x, 0);
        seed(x, im.seaH - 1);
    }
    for (int y = 0; y < im.seaH; ++y) {
        seed(0, y);
        seed(im.seaW - 1, y);
    }
    while (!q.empty()) {
        const int i = q.front();
        q.pop_front();
        const int x = i % im.seaW, y = i / im.seaW;
        if (x > 0) seed(x - 1, y);
        if (x + 1 < im.seaW) seed(x + 1, y);
        if (y > 0) seed(x, y - 1);
        if (y + 1 < im.seaH) seed(x, y + 1);
    }
    return dem;
}

Dem::~Dem() = default;

bool Dem::toPost(LatLon p, double& col, double& row) const
{
    if (!impl_->toDem) return impl_->toPostLocked(p.lonDeg, p.latDeg, col, row); // pure arithmetic
    std::lock_guard lock(impl_->mutex);
    return impl_->toPostLocked(p.lonDeg, p.latDeg, col, row);
}

void Dem::toPostMany(const LatLon* points, std::size_t count, double* col, double* row) const
{
    std::unique_lock lock(impl_->mutex, std::defer_lock);
    if (impl_->toDem) lock.lock();
    for (std::size_t i = 0; i < count; ++i)
        if (!impl_->toPostLocked(points[i].lonDeg, points[i].latDeg, col[i], row[i])) col[i] = row[i] = std::nan("");
}

LatLon Dem::fromPost(double col, double row) const
{
    double x = gt_[0] + gt_[1] * (col + 0.5) + gt_[2] * (row + 0.5);
    double y = gt_[3] + gt_[4] * (col + 0.5) + gt_[5] * (row + 0.5);
    if (impl_->fromDem) {
        std::lock_guard lock(impl_->mutex);
        impl_->fromDem->Transform(1, &x, &y);
    }
    return {y, wrapLon(x)};
}

ElevationSample Dem::sample(LatLon p) const
{
    ElevationSample s;
    sampleMany(&p, 1, &s);
    return s;
}

void Dem::sampleMany(const LatLon* points, std::size_t count, ElevationSample* out) const
{
    // Many points: their post coordinates in one call, then a sampler's vectorised runs, the same
    // values (DemSampler::at is this loop's rule: fallback off the raster or where the projection
    // fails, the edge posts within half a post of the edge) at a fraction of the time, its blocks
    // fetched once instead of four hash lookups a point.
    if (count >= 64) {
        constexpr std::size_t kPiece = 4096;
        std::vector<double> col(std::min(count, kPiece)), row(col.size());
        DemSampler sampler(*this);
        for (std::size_t k0 = 0; k0 < count; k0 += kPiece) {
            const std::size_t n = std::min(kPiece, count - k0);
            toPostMany(points + k0, n, col.data(), row.data());
            sampler.atMany(static_cast<int>(n), col.data(), row.data(), out + k0);
        }
        return;
    }
    std::lock_guard lock(impl_->mutex);
    Impl& im = *impl_;
    for (std::size_t k = 0; k < count; ++k) {
        ElevationSample& s = out[k];
        double col = 0, row = 0;
        if (!im.toPostLocked(points[k].lonDeg, points[k].latDeg, col, row) || !std::isfinite(col) || !std::isfinite(row) || col < -0.5 ||
            row < -0.5 || col > width_ - 0.5 || row > height_ - 0.5) {
            s = {policy_.fallbackElevationM, false, true};
            continue;
        }
        // Off the raster beyond half a post: fallback (above). Within half a post of the edge the
        // nearest edge posts are used.
        const double c = std::clamp(col, 0.0, width_ - 1.0), r = std::clamp(row, 0.0, height_ - 1.0);
        s = bilinearPosts(c, r, width_, height_, [&](int ci, int ri, PostState& st) { return im.postLocked(ci, ri, &st); });
    }
}

float Dem::post(int col, int row, PostState* state) const
{
    std::lock_guard lock(impl_->mutex);
    return impl_->postLocked(col, row, state);
}

void Dem::fillWindow(DemWindow& w) const
{
    std::lock_guard lock(impl_->mutex);
    const int c0 = std::max(0, w.col0), r0 = std::max(0, w.row0);
    const int c1 = std::min(width_, w.col0 + w.width), r1 = std::min(height_, w.row0 + w.height);
    if (c0 >= c1 || r0 >= r1) return;
    for (int by = r0 / kBlockPosts; by <= (r1 - 1) / kBlockPosts; ++by)
        for (int bx = c0 / kBlockPosts; bx <= (c1 - 1) / kBlockPosts; ++bx) {
            const DemBlockData& b = impl_->block(bx, by);
            const int ya = std::max(r0, b.y0), yb = std::min(r1, b.y0 + b.h);
            const int xa = std::max(c0, b.x0), xb = std::min(c1, b.x0 + b.w);
            for (int y = ya; y < yb; ++y) {
                const std::size_t src = static_cast<std::size_t>(y - b.y0) * b.w + (xa - b.x0);
                const std::size_t dst = static_cast<std::size_t>(y - w.row0) * w.width + (xa - w.col0);
                std::copy(b.values.begin() + src, b.values.begin() + src + (xb - xa), w.values.begin() + dst);
                std::copy(b.state.begin() + src, b.state.begin() + src + (xb - xa), w.state.begin() + dst);
            }
        }
}

namespace {
/// The half-cell steps of maxElevationAlong's walk: n + 1 of them from (c0, r0) to (c1, r1).
int stepsAlong(double c0, double r0, double c1, double r1, double cell)
{
    return std::max(1, static_cast<int>(std::ceil(std::hypot(c1 - c0, r1 - r0) / cell * 2)));
}
} // namespace

/// The coarse maximum around step k of n along the segment: the cell and its neighbours
/// (bilinear reads reach a post beyond, and a line sampled at half-cell steps may cut a corner).
double Dem::maxAroundStep(double c0, double r0, double c1, double r1, int k, int n) const
{
    const Impl& im = *impl_;
    const double cell = im.maxCellPosts;
    const double t = static_cast<double>(k) / n;
    const int cx = static_cast<int>(std::floor((c0 + t * (c1 - c0)) / cell));
    const int cy = static_cast<int>(std::floor((r0 + t * (r1 - r0)) / cell));
    double m = policy_.fallbackElevationM;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int x = cx + dx, y = cy + dy;
            if (x < 0 || y < 0 || x >= im.maxW || y >= im.maxH) continue;
            m = std::max(m, static_cast<double>(im.maxGrid[static_cast<std::size_t>(y) * im.maxW + x]));
        }
    return m;
}

double Dem::maxElevationAlong(double c0, double r0, double c1, double r1) const
{
    const int n = stepsAlong(c0, r0, c1, r1, impl_->maxCellPosts);
    double m = policy_.fallbackElevationM;
    for (int k = 0; k <= n; ++k) m = std::max(m, maxAroundStep(c0, r0, c1, r1, k, n));
    return m;
}

Dem::BoundAhead Dem::boundAhead(double c0, double r0, double c1, double r1) const
{
    BoundAhead b;
    b.c0_ = c0;
    b.r0_ = r0;
    b.dc_ = c1 - c0;
    b.dr_ = r1 - r0;
    b.n_ = stepsAlong(c0, r0, c1, r1, impl_->maxCellPosts);
    b.suffix_.resize(b.n_ + 1);
    double m = policy_.fallbackElevationM;
    for (int k = b.n_; k >= 0; --k) b.suffix_[k] = m = std::max(m, maxAroundStep(c0, r0, c1, r1, k, b.n_));
    return b;
}

bool Dem::isSeaAtPost(double col, double row) const
{
    if (col < -0.5 || row < -0.5 || col > width_ - 0.5 || row > height_ - 0.5) return false;
    const int x = std::clamp(static_cast<int>((col + 0.5) / impl_->seaStepX), 0, impl_->seaW - 1);
    const int y = std::clamp(static_cast<int>((row + 0.5) / impl_->seaStepY), 0, impl_->seaH - 1);
    return impl_->sea[static_cast<std::size_t>(y) * impl_->seaW + x] != 0;
}

bool Dem::isSea(LatLon p) const
{
    double col = 0, row = 0;
    if (!toPost(p, col, row)) return false;
    return isSeaAtPost(col, row);
}

std::string Dem::crsName() const
{
    OGRSpatialReference srs;
    if (srs.importFromWkt(crsWkt_.c_str()) != OGRERR_NONE) return "unknown";
    const char* name = srs.GetName();
    const char* auth = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    std::string s = name ? name : "unnamed";
    if (auth && code) s += std::string(" (") + auth + ":" + code + ")";
    return s;
}

DemStats Dem::stats() const
{
    std::lock_guard lock(impl_->mutex);
    return impl_->stats;
}

DemScan scanDem(const std::string& path)
{
    GDALAllRegister();
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!ds) throwOpenError(path, path, "a raster DEM");
    GDALRasterBand* band = ds->GetRasterBand(1);
    int ok = 0;
    const double nd = band->GetNoDataValue(&ok);
    const bool hasNd = ok != 0;
    const auto [scale, offset] = valueToMetres(*band); // the same conversion as Dem::open (feet too)
    DemScan scan;
    scan.minM = 1e300;
    scan.maxM = -1e300;
    const int W = ds->GetRasterXSize(), H = ds->GetRasterYSize();
    std::vector<double> row(static_cast<std::size_t>(W) * 64);
    for (int y0 = 0; y0 < H; y0 += 64) {
        const int h = std::min(64, H - y0);
        if (band->RasterIO(GF_Read, 0, y0, W, h, row.data(), W, h, GDT_Float64, 0, 0) != CE_None)
            throw InputError(describe(path, "", std::string("read failed: ") + CPLGetLastErrorMsg()));
        for (std::size_t i = 0; i < static_cast<std::size_t>(W) * h; ++i) {
            if (isVoidValue(row[i], hasNd, nd)) {
                ++scan.voidPosts;
                continue;
            }
            ++scan.validPosts;
            const double m = row[i] * scale + offset;
            scan.minM = std::min(scan.minM, m);
            scan.maxM = std::max(scan.maxM, m);
        }
    }
    return scan;
}

} // namespace sarsnap::core

namespace sarsnap::core {

DemSampler::DemSampler(const Dem& dem) : dem_(dem) {}

const DemBlockData* DemSampler::blockOf(int bx, int by)
{
    for (const auto& [x, y, blk] : recent_)
        if (blk && x == bx && y == by) return blk.get();
    std::shared_ptr<const DemBlockData> blk;
    {
        std::lock_guard lock(dem_.impl_->mutex);
        blk = dem_.impl_->acquire(bx, by);
    }
    recent_[next_] = {bx, by, blk};
    next_ = (next_ + 1) % recent_.size();
    return blk.get();
}

float DemSampler::post(int col, int row, PostState& state)
{
    col = std::clamp(col, 0, dem_.width() - 1);
    row = std::clamp(row, 0, dem_.height() - 1);
    const DemBlockData* b = blockOf(col / kBlockPosts, row / kBlockPosts);
    const std::size_t i = static_cast<std::size_t>(row - b->y0) * b->w + (col - b->x0);
    state = b->state[i];
    return b->values[i];
}

ElevationSample DemSampler::at(double col, double row)
{
    if (!(col >= -0.5 && row >= -0.5 && col <= dem_.width() - 0.5 && row <= dem_.height() - 0.5))
        return {dem_.voidPolicy().fallbackElevationM, false, true};
    // The same rule as Dem::sampleMany: clamped to the edge posts within half a post of the edge.
    const double c = std::clamp(col, 0.0, dem_.width() - 1.0), r = std::clamp(row, 0.0, dem_.height() - 1.0);
    const int W = dem_.width(), H = dem_.height();
    // Mostly the cell's four posts lie in one block: find it once, not once a post (the same
    // posts bilinearPosts asks for; a cell across a block edge goes through post()).
    const int c0 = std::min(static_cast<int>(c), std::max(0, W - 2)), r0 = std::min(static_cast<int>(r), std::max(0, H - 2));
    const DemBlockData* b = blockOf(c0 / kBlockPosts, r0 / kBlockPosts);
    const int c1 = std::min(c0 + 1, W - 1), r1 = std::min(r0 + 1, H - 1);
    if (c1 < b->x0 + b->w && r1 < b->y0 + b->h)
        return bilinearPosts(c, r, W, H, [b](int ci, int ri, PostState& st) {
            const std::size_t i = static_cast<std::size_t>(ri - b->y0) * b->w + (ci - b->x0);
            st = b->state[i];
            return b->values[i];
        });
    return bilinearPosts(c, r, W, H, [this](int ci, int ri, PostState& st) { return post(ci, ri, st); });
}

namespace {
/// at()'s bilinearPosts for points whose four posts are all inside block b (c, r already in
/// [0, W - 2] x [0, H - 2], so the clamps are no-ops): operation for operation the same values,
/// and with kFallback the same flag, from the block's fallback posts as floats (GCC 12 has no
/// byte gather, and reading the post states would keep the loop scalar).
template <bool kFallback>
[[gnu::noinline]] void bilinearInBlock(int m, const double* __restrict col, const double* __restrict row, const DemBlockData& b,
                                       double* __restrict v, std::uint8_t* __restrict fallback)
{
    const float* values = b.values.data();
    const float* fb = kFallback ? b.fallbackPost.data() : nullptr;
    const int w = b.w, x0 = b.x0, y0 = b.y0;
    for (int k = 0; k < m; ++k) {
        const double c = col[k], r = row[k];
        const int c0 = static_cast<int>(c), r0 = static_cast<int>(r);
        const double fx = c - c0, fy = r - r0;
        const int i = (r0 - y0) * w + (c0 - x0);
        const double v00 = values[i], v10 = values[i + 1], v01 = values[i + w], v11 = values[i + w + 1];
        const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
        v[k] = w00 * v00 + w10 * v10 + w01 * v01 + w11 * v11;
        if constexpr (kFallback)
            fallback[k] = static_cast<std::uint8_t>(((fb[i] > 0) & (w00 > 1e-12)) | ((fb[i + 1] > 0) & (w10 > 1e-12)) |
                                                    ((fb[i + w] > 0) & (w01 > 1e-12)) | ((fb[i + w + 1] > 0) & (w11 > 1e-12)));
    }
}
} // namespace

void DemSampler::atMany(int m, const double* col, const double* row, ElevationSample* out)
{
    constexpr int kRun = 64, kMinRun = 8;
    const int W = dem_.width(), H = dem_.height();
    auto pointByPoint = [&](int k0, int n) {
        for (int k = k0; k < k0 + n; ++k)
            out[k] = std::isfinite(col[k]) && std::isfinite(row[k]) ? at(col[k], row[k])
                                                                    : ElevationSample{dem_.voidPolicy().fallbackElevationM, false, true};
    };
    // A run whose cells (their far posts included) lie inside the raster's interior and in one
    // block goes through the loop; one across a block edge is halved (a ray crosses a block edge
    // every 256 posts), anything else (NaN, off the raster) goes point by point.
    auto run = [&](auto& self, int k0, int n) -> void {
        double cMin = 1e300, cMax = -1e300, rMin = 1e300, rMax = -1e300;
        bool nan = false; // std::min and std::max pass over NaN: tested apart
        for (int k = k0; k < k0 + n; ++k) {
            cMin = std::min(cMin, col[k]);
            cMax = std::max(cMax, col[k]);
            rMin = std::min(rMin, row[k]);
            rMax = std::max(rMax, row[k]);
            nan |= (col[k] != col[k]) | (row[k] != row[k]);
        }
        if (nan || !(cMin >= 0 && rMin >= 0 && cMax < W - 1 && rMax < H - 1)) return pointByPoint(k0, n);
        // The block of the run's first cell (one the ray does read), holding every other cell.
        const DemBlockData* b = blockOf(static_cast<int>(col[k0]) / kBlockPosts, static_cast<int>(row[k0]) / kBlockPosts);
        if (!(cMin >= b->x0 && rMin >= b->y0 && static_cast<int>(cMax) + 1 < b->x0 + b->w && static_cast<int>(rMax) + 1 < b->y0 + b->h)) {
            if (n < 2 * kMinRun) return pointByPoint(k0, n);
            self(self, k0, n / 2);
            return self(self, k0 + n / 2, n - n / 2);
        }
        double v[kRun];
        std::uint8_t fb[kRun] = {};
        if (b->anyFallback) bilinearInBlock<true>(n, col + k0, row + k0, *b, v, fb);
        else bilinearInBlock<false>(n, col + k0, row + k0, *b, v, fb);
        for (int k = 0; k < n; ++k) out[k0 + k] = {v[k], true, fb[k] != 0};
        vectorised_ += n;
    };
    for (int k0 = 0; k0 < m; k0 += kRun) run(run, k0, std::min(kRun, m - k0));
}

DemWindow readDemWindow(const Dem& dem, int col0, int row0, int width, int height)
{
    DemWindow w;
    w.col0 = col0;
    w.row0 = row0;
    w.width = std::max(1, width);
    w.height = std::max(1, height);
    w.values.assign(static_cast<std::size_t>(w.width) * w.height, static_cast<float>(dem.voidPolicy().fallbackElevationM));
    w.state.assign(w.values.size(), PostState::Fallback);
    dem.fillWindow(w);
    return w;
}

} // namespace sarsnap::core
