#pragma once
// Stage 2, shadows (report section III): intervening terrain rays from the radar to the patch's
// near edge (minimum depression tangent per ray, interpolated to the columns), then the
// intrapatch front-to-back tangent sweep per column over terrain + feature heights, starting from
// the intervening result. Earth curvature with k-factor refraction, or the report's flat earth.
#include "base/Progress.h"
#include "patch/PatchGeometry.h"
#include "patch/PatchParams.h"
#include "patch/PlanView.h"
#include "scene/Scene.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

namespace sarsnap::core {

struct InterveningResult {
    std::vector<double> rayTangents;    ///< minimum depression tangent per ray
    std::vector<double> columnTangents; ///< interpolated to the N columns
    double offDemFraction = 0.0;        ///< of ray length off the loaded DEM (fallback elevation)
    int samples = 0;                    ///< terrain samples taken along all rays
    int skipped = 0;                    ///< samples not needed: rays stopped once they could not rise
};

struct ShadowResult {
    InterveningResult intervening;
    cv::Mat mask;              ///< CV_8U, 1 lit, 0 shadow (before smoothing)
    cv::Mat smoothed;          ///< CV_32F 0..1, the mask after the low-pass kernel
    cv::Mat intrapatchTerrain; ///< CV_32F, the terrain the sweep used (32x32 expanded, or full)
    int shadowedPixels = 0;
    int shadowedByIntervening = 0;    ///< shadow pixels already hidden at the sweep's start tangent
    bool interveningOccludes = false; ///< false: nothing in the radar's path rises above the rays
    bool intrapatchSkipped = false;   ///< radial: the radar above every back-facing slope, no sweep inside the patch
    int rayStride = 1;                ///< radial: one pixel ray in rayStride traced over the DEM
    long intrapatchSamples = 0;       ///< radial: surface samples inside the patch
    int outerFeatures = 0;            ///< radial: 3-D features outside the patch within their longest shadow
    int outerMarginPx = 0;            ///< radial: the frame around the patch they were rasterised in
    double outerReachM = 0;           ///< radial: the longest shadow they can cast, metres
    bool outerCapped = false;         ///< radial: the frame was limited to half the patch side
    int raysShadedByOuter = 0;        ///< radial: rays whose horizon they raised
};

/// Depression tangent from the radar (altitude altM) to a point at ground distance d and
/// elevation h; with curvature the point drops by d^2 / (2 k R).
inline double depressionTangent(double altM, double h, double d, double twoRe)
{
    return (altM - h + (twoRe > 0 ? d * d / twoRe : 0.0)) / d;
}

/// A source the visibility engine sees from: a point (the radar, at patch coordinates x, y metres
/// and altM metres MSL) or a direction at infinity (the sun). One engine, two sources: a pixel is
/// lit when no terrain or feature between it and the source rises above the line to the source.
struct VisibilitySource {
    bool atInfinity = false;
    double x = 0, y = 0, altM = 0; ///< point source: patch frame, metres; altitude MSL, metres
    /// Source at infinity: unit horizontal vector (patch frame) of the direction its light
    /// travels (away from the source), and the tangent of the source's elevation (> 0).
    double ux = 0, uy = 1, tanElevation = 1;
    static VisibilitySource radarOf(const PatchGeometry& g) { return {false, g.radarX(), g.radarY(), g.radarAltM(), 0, 1, 1}; }
    /// From the source's azimuth (degrees true, towards the source) and elevation (degrees).
    static VisibilitySource sunAt(const PatchGeometry& g, double azimuthDeg, double elevationDeg);
};

/// The engine's tangent for a source at infinity: minus the height of the point (elevation h at
/// patch coordinates px, py, light coordinate s) above the family of parallel light rays, so
/// that, as with depression tangents, a point is lit when its value is not above the running
/// minimum of the points before it. The earth drops by r^2 / twoRe from the patch centre's plane.
inline double sunTangent(double h, double px, double py, double s, double tanElevation, double twoRe)
{
    return -(h - (twoRe > 0 ? (px * px + py * py) / twoRe : 0.0) + s * tanElevation);
}

class RayFanLattice;

/// Ray samples between exact conversions (base/Knots.h): the map from the patch frame to the
/// DEM is smooth, and a projected DEM then pays for its serialised CRS transformation once per
/// 32 samples, not per sample.
constexpr int kRayKnotEvery = 32;

/// Intervening terrain along rays from the radar: samples at a fixed step, bilinear on the DEM
/// through a per-ray DemSampler (so only the blocks a ray crosses are read, with the DEM's lock
/// taken per block, not per sample; several DEMs: the scene's own sampling). A ray stops early
/// once no terrain further along (none is higher than the DEM's maximum) could come below the
/// minimum tangent found so far: it can no longer cast a shadow that is not cast already.
class RayTerrain {
public:
    RayTerrain(const Scene& scene, const PatchGeometry& g, double altM, double twoRe);
    /// For a source at infinity: traceFrom's tangents are minus the height of the surface above
    /// the sun-ray family, h - r^2 / twoRe + s tan(elevation), s the coordinate along the light.
    RayTerrain(const Scene& scene, const PatchGeometry& g, const VisibilitySource& source, double twoRe);
    struct Trace {
        double tanMin = 1e300;        ///< minimum depression tangent over the samples taken
        double offDemM = 0;           ///< length of the ray off the DEM (fallback elevation)
        double lengthM = 0;           ///< length traced (up to the stop)
        int samples = 0, skipped = 0; ///< samples taken; samples not needed after the early stop
    };
    /// Samples at distances step, 2 step, ..., n step from the radar along (ux, uy).
    Trace trace(double ux, double uy, double step, int n) const { return traceFrom(g_.radarX(), g_.radarY(), ux, uy, step, n, 0); }
    /// Samples at distances step .. n step from (ox, oy) along (ux, uy); for a source at infinity
    /// `sAtOrigin` is the light coordinate of the origin (it falls by one per metre traced, the
    /// trace running towards the source).
    Trace traceFrom(double ox, double oy, double ux, double uy, double step, int n, double sAtOrigin) const;
    /// Post coordinates of the radar's ray knots from `fan` where it holds them (it must outlive
    /// the traces; the single-DEM case only).
    void useFan(const RayFanLattice* fan) { fan_ = fan; }

private:
    const Scene& scene_;
    const PatchGeometry& g_;
    const Dem* dem_ = nullptr; ///< the single DEM, or null for multi-DEM scenes
    double altM_, twoRe_, hmax_;
    bool infinite_ = false;
    double tanElev_ = 0;
    const RayFanLattice* fan_ = nullptr;
};

/// WGS84 points at distances step, 2 step, ..., n step from (x0, y0) along the unit direction
/// (ux, uy) of the patch frame: exact every 32 samples and at the end, linear in between (the
/// projection is smooth over such spans; the error is far below a DEM post).
void rayPoints(const PatchGeometry& g, double x0, double y0, double ux, double uy, double step, int n, std::vector<LatLon>& out);

InterveningResult traceIntervening(const Scene& scene, const PatchGeometry& g, const ShadowParams& p, const Progress* progress = nullptr);

/// The direction at infinity of a source seen across the patch, in the patch frame.
inline VisibilitySource VisibilitySource::sunAt(const PatchGeometry& g, double azimuthDeg, double elevationDeg)
{
    const double a = azimuthDeg * 3.14159265358979323846 / 180.0, e = elevationDeg * 3.14159265358979323846 / 180.0;
    const auto ax = g.axes();
    // Towards the source in (east, north); the light travels the other way.
    const double te = std::sin(a), tn = std::cos(a);
    VisibilitySource s;
    s.atInfinity = true;
    s.ux = -(te * ax.xEast + tn * ax.xNorth);
    s.uy = -(te * ax.yEast + tn * ax.yNorth);
    const double l = std::hypot(s.ux, s.uy);
    s.ux /= l;
    s.uy /= l;
    s.tanElevation = std::tan(e);
    return s;
}

/// With `progress`: cancellable inside the sweep (per ray or column band), reporting
/// fromPercent..toPercent.
ShadowResult computeShadows(const Scene& scene, const PatchGeometry& g, const PlanView& pv, const ShadowParams& p,
                            const Progress* progress = nullptr, double fromPercent = 0, double toPercent = 100);

} // namespace sarsnap::core
