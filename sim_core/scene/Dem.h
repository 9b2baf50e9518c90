#pragma once
// A terrain grid read through GDAL: any raster DEM (DTED 0/1/2, SRTM .hgt, also /vsizip/,
// GeoTIFF in any CRS, VRT mosaics). Queries are in WGS84 lat/lon with bilinear interpolation.
//
// Reads are block-wise (DemBlockCache) so that a long intervening-terrain trace reads only the
// blocks it crosses, as the 1989 report's 1-minute blocks did. Voids (nodata, NaN) are handled
// per block when it is read: a void region that fits inside VoidPolicy::maxFillSpanPosts posts in
// both directions is filled by inverse-distance interpolation from its valid rim; larger regions
// take VoidPolicy::fallbackElevationM and are flagged, so later stages can report the fraction of
// a patch that rests on fallback terrain.
#include "base/Geo.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sarsnap::core {

struct VoidPolicy {
    /// A void region is "small" when its bounding box spans at most this many posts in rows and
    /// in columns (32 posts = 2.9 km at 3 arc-seconds); small voids are filled by interpolation.
    int maxFillSpanPosts = 32;
    /// Elevation given to larger void regions (SRTM stores the ocean as void): sea level unless
    /// the scene says otherwise. Also used for terrain off the DEM.
    double fallbackElevationM = 0.0;
};

/// Counters of the block cache and void handling, for tests and benchmarks.
struct DemStats {
    std::int64_t blocksRead = 0;        ///< blocks read from GDAL (cache misses)
    std::int64_t blockHits = 0;         ///< block lookups served from the cache
    std::int64_t filledVoidPosts = 0;   ///< void posts filled by interpolation, in blocks read so far
    std::int64_t fallbackVoidPosts = 0; ///< void posts given the fallback elevation, in blocks read so far
};

/// Per-post state of the elevation.
enum class PostState : std::uint8_t { Valid = 0, Filled = 1, Fallback = 2 };

struct ElevationSample {
    double elevationM = 0.0; ///< metres above mean sea level (the DEM's vertical datum)
    bool onDem = false;      ///< false when the point lies outside the raster
    bool fallback = false;   ///< true when off the DEM or interpolated from a fallback (large void) post
};

struct DemBlockData;
struct DemWindow;
class DemSampler;

class Dem {
public:
    /// Opens a DEM. Throws InputError naming the file when GDAL cannot read it, it has no
    /// georeference, or it holds no valid elevation at all.
    static std::shared_ptr<Dem> open(const std::string& path, const VoidPolicy& policy = {}, std::size_t cacheBytes = 256u << 20);
    ~Dem();
    Dem(const Dem&) = delete;
    Dem& operator=(const Dem&) = delete;

    /// Bilinear elevation at a WGS84 point. Thread-safe.
    ElevationSample sample(LatLon p) const;
    /// Samples many points at once (one coordinate transformation call; from 64 points on, through
    /// a DemSampler, the same values). Thread-safe.
    void sampleMany(const LatLon* points, std::size_t count, ElevationSample* out) const;

    /// Elevation of one post after void handling, and its state. Indices are clamped. Thread-safe.
    float post(int col, int row, PostState* state = nullptr) const;

    /// True where the sea rule marks the point as sea: at or below 0 m and connected through such
    /// posts (or void) to the DEM's edge. Evaluated on an overview grid of at most
    /// kSeaMaskMaxPosts a side. Off the DEM: false.
    bool isSea(LatLon p) const;
    /// The sea rule at fractional post coordinates (no CRS transformation).
    bool isSeaAtPost(double col, double row) const;

    /// WGS84 -> fractional post coordinates (column, row; post centres at integers). Returns false
    /// where the CRS transformation fails.
    bool toPost(LatLon p, double& col, double& row) const;
    /// Many points at once; locks only when a CRS transformation is involved (it is not
    /// thread-safe), so geographic WGS84 DEMs convert in parallel without contention.
    void toPostMany(const LatLon* points, std::size_t count, double* col, double* row) const;
    /// Post coordinates -> WGS84.
    LatLon fromPost(double col, double row) const;

    const std::string& path() const { return path_; }
    const std::string& driver() const { return driver_; }
    std::string crsName() const;
    const std::string& crsWkt() const { return crsWkt_; }
    bool geographic() const { return geographic_; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::array<double, 6>& geoTransform() const { return gt_; }
    /// Approximate post spacing in metres at the DEM's centre (smaller of the two axes).
    double postSpacingM() const { return postSpacingM_; }
    /// Bounding box in WGS84 (west, south, east, north) of the raster's outline.
    std::array<double, 4> boundsWgs84() const { return bounds_; }
    /// Elevation range and void count seen on the overview read at open (exact when the raster
    /// is no larger than the overview).
    double overviewMinM() const { return overviewMin_; }
    double overviewMaxM() const { return overviewMax_; }
    /// An upper bound of the elevation along the segment between two post positions (a coarse
    /// grid of per-cell maxima built at open; off the raster: the fallback elevation). Lets a
    /// ray trace stop once nothing ahead could rise above what it has already met.
    double maxElevationAlong(double col0, double row0, double col1, double row1) const;
    /// maxElevationAlong from any point of the segment to its end, for a trace that asks again and
    /// again as it advances: one walk, back from the end.
    class BoundAhead {
    public:
        /// The bound from the point of the segment nearest (col, row) on (conservatively: from
        /// the half-cell step at or before it).
        double from(double col, double row) const
        {
            const double t = ((col - c0_) * dc_ + (row - r0_) * dr_) / std::max(dc_ * dc_ + dr_ * dr_, 1e-300);
            if (!(t == t)) return suffix_[0]; // NaN: the whole segment's bound
            const int k = static_cast<int>(std::clamp(std::floor(t * n_), 0.0, static_cast<double>(n_)));
            return suffix_[k];
        }

    private:
        friend class Dem;
        double c0_ = 0, r0_ = 0, dc_ = 0, dr_ = 0;
        int n_ = 0;
        std::vector<double> suffix_; ///< suffix_[k]: the bound over steps k..n
    };
    BoundAhead boundAhead(double col0, double row0, double col1, double row1) const;
    /// No post of the DEM (after void handling) is higher than this, metres.
    double maxElevationBoundM() const { return std::max(maxBound_, policy_.fallbackElevationM); }
    const VoidPolicy& voidPolicy() const { return policy_; }
    DemStats stats() const;
    /// Copies the void-handled posts of w's rectangle into w (one lock, block by block).
    void fillWindow(DemWindow& w) const;
    static constexpr int kSeaMaskMaxPosts = 4096;

private:
    friend class DemSampler;
    Dem() = default;
    double maxAroundStep(double c0, double r0, double c1, double r1, int k, int n) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_, driver_, crsWkt_;
    bool geographic_ = false;
    int width_ = 0, height_ = 0;
    std::array<double, 6> gt_{};
    std::array<double, 4> bounds_{};
    double postSpacingM_ = 0.0;
    double overviewMin_ = 0.0, overviewMax_ = 0.0, maxBound_ = 0.0;
    VoidPolicy policy_;
};

/// Bilinear sampling for one thread that reads only the blocks it touches: it keeps the last few
/// blocks it used and takes the DEM's lock only to fetch another, so long ray traces across a
/// mosaic read exactly the blocks they cross without contending per sample. Not thread-safe:
/// one per thread (or per ray).
class DemSampler {
public:
    explicit DemSampler(const Dem& dem);
    /// Bilinear at fractional post coordinates; off the raster: fallback, onDem false.
    ElevationSample at(double col, double row);
    /// at() for m points (non-finite coordinates: off the raster), the same values: a run of
    /// points whose cells all lie in one block is one loop the compiler vectorises (a ray's
    /// samples mostly are).
    void atMany(int m, const double* col, const double* row, ElevationSample* out);
    /// Samples atMany took through its vectorised loop (the rest went point by point).
    long vectorisedSamples() const { return vectorised_; }

private:
    float post(int col, int row, PostState& state);
    const DemBlockData* blockOf(int bx, int by); ///< block (bx, by), from recent_ or fetched into it
    const Dem& dem_;
    struct Recent {
        int bx = -1, by = -1;
        std::shared_ptr<const DemBlockData> block;
    };
    std::array<Recent, 4> recent_{};
    std::size_t next_ = 0;
    long vectorised_ = 0;
};

/// Full scan of a DEM's raw values (no void handling): for `scene info`.
struct DemScan {
    double minM = 0.0, maxM = 0.0;
    std::int64_t voidPosts = 0;
    std::int64_t validPosts = 0;
};
DemScan scanDem(const std::string& path);

} // namespace sarsnap::core

namespace sarsnap::core {

/// A dense copy of a rectangle of posts after void handling, for hot loops that would otherwise
/// lock the block cache per sample. Posts outside the raster hold the fallback elevation and
/// state Fallback.
struct DemWindow {
    int col0 = 0, row0 = 0, width = 0, height = 0;
    std::vector<float> values;
    std::vector<PostState> state;
    /// Bilinear elevation at fractional post coordinates; `fallback` set when any post used is a
    /// fallback post or the point is off the raster.
    double bilinear(double col, double row, bool& fallback) const;
};

} // namespace sarsnap::core

// Here, not at the top: Bilinear.h needs this header's ElevationSample and PostState.
#include "scene/Bilinear.h"

namespace sarsnap::core {

// Inline: the plan view calls it for every pixel.
inline double DemWindow::bilinear(double col, double row, bool& fallback) const
{
    const double c = col - col0, r = row - row0;
    if (!(c >= 0 && r >= 0 && c <= width - 1 && r <= height - 1)) {
        fallback = true;
        const int ci = std::clamp(static_cast<int>(std::lround(c)), 0, width - 1);
        const int ri = std::clamp(static_cast<int>(std::lround(r)), 0, height - 1);
        return values[static_cast<std::size_t>(ri) * width + ci];
    }
    const ElevationSample s = bilinearPosts(c, r, width, height, [this](int ci, int ri, PostState& st) {
        const std::size_t i = static_cast<std::size_t>(ri) * width + ci;
        st = state[i];
        return static_cast<double>(values[i]);
    });
    if (s.fallback) fallback = true;
    return s.elevationM;
}

/// Reads posts [col0, col0 + width) x [row0, row0 + height) (clipped posts take the fallback).
DemWindow readDemWindow(const Dem& dem, int col0, int row0, int width, int height);

} // namespace sarsnap::core
