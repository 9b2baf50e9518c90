#include "patch/PatchGeometry.h"

#include "base/Error.h"
#include "base/Units.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <sstream>

namespace sarsnap::core {

namespace {
/// Stateless and const, hence shared by every geometry and thread.
const GeographicLib::AzimuthalEquidistant& aeqd()
{
    static const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
    return projection;
}

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}
} // namespace

double foldSquintDeg(double losAzimuthDeg, double headingDeg)
{
    double d = std::abs(wrap180(losAzimuthDeg - headingDeg));
    if (d > 90.0) d = 180.0 - d;
    return d;
}

PatchRequest patchAtRangeBearing(LatLon centre, double scaleNmi, int grid, double rangeNmi, double bearingDeg, double altFt,
                                 double headingDeg)
{
    PatchRequest r;
    r.center = centre;
    r.scaleNmi = scaleNmi;
    r.grid = grid;
    r.ownship.position = pointAtRangeBearingTo(centre, nmiToM(rangeNmi), bearingDeg);
    r.ownship.altFt = altFt;
    r.ownship.headingDeg = headingDeg;
    return r;
}

PatchGeometry::PatchGeometry(const PatchRequest& request, const GeometryLimits& limits) : req_(request)
{
    const auto& r = req_;
    if (!std::isfinite(r.center.latDeg) || std::abs(r.center.latDeg) > 90 || !std::isfinite(r.center.lonDeg))
        throw InputError(
            describe("request", "center",
                     "latitude must be -90..90 and longitude finite, got " + num(r.center.latDeg) + "," + num(r.center.lonDeg)));
    if (!std::isfinite(r.ownship.position.latDeg) || std::abs(r.ownship.position.latDeg) > 90 || !std::isfinite(r.ownship.position.lonDeg))
        throw InputError(describe("request", "ownship", "latitude must be -90..90 and longitude finite"));
    if (r.grid < limits.minGrid || r.grid > limits.maxGrid)
        throw InputError(describe("request", "grid",
                                  "must be " + std::to_string(limits.minGrid) + ".." + std::to_string(limits.maxGrid) + ", got " +
                                      std::to_string(r.grid)));
    if (!std::isfinite(r.scaleNmi) || r.scaleNmi < limits.minScaleNmi || r.scaleNmi > limits.maxScaleNmi)
        throw InputError(describe("request", "scaleNmi",
                                  "must be " + num(limits.minScaleNmi) + ".." + num(limits.maxScaleNmi) + " nmi, got " + num(r.scaleNmi)));
    if (!std::isfinite(r.ownship.altFt) || r.ownship.altFt <= 0)
        throw InputError(describe("request", "ownship.altFt", "must be > 0 ft MSL, got " + num(r.ownship.altFt)));
    if (!std::isfinite(r.ownship.headingDeg)) throw InputError(describe("request", "ownship.headingDeg", "must be finite"));

    sideM_ = nmiToM(r.scaleNmi);
    pixelM_ = sideM_ / r.grid;
    const GeodesicInverse g = geodesicInverse(r.ownship.position, r.center);
    rangeM_ = g.distanceM;
    if (rangeM_ > nmiToM(limits.maxRangeNmi) + 1e-3) // a millimetre of slack for ranges placed at the limit
        throw InputError(describe("request", "range",
                                  "ground range to the patch centre is " + num(mToNmi(rangeM_)) + " nmi; the limit is " +
                                      num(limits.maxRangeNmi) + " nmi"));
    if (rangeM_ < 1.0) {
        // Radar directly above the patch centre: no line of sight azimuth, so the patch is
        // oriented along the heading.
        losAzDeg_ = wrap180(r.ownship.headingDeg);
        bearingDeg_ = losAzDeg_;
    } else {
        losAzDeg_ = g.azimuth2Deg;
        bearingDeg_ = g.azimuth1Deg;
    }
    squintDeg_ = foldSquintDeg(bearingDeg_, r.ownship.headingDeg);
    const double a = losAzDeg_ * kDegToRad;
    uy_e_ = std::sin(a); // y: away from the radar
    uy_n_ = std::cos(a);
    ux_e_ = std::cos(a); // x: to the right of the line of sight
    ux_n_ = -std::sin(a);
    latLonToXY(r.ownship.position, radarX_, radarY_);
}

void PatchGeometry::pixelToXY(double row, double col, double& x, double& y) const
{
    const double half = req_.grid / 2.0;
    x = (col - half) * pixelM_;
    y = (half - row) * pixelM_;
}

void PatchGeometry::xyToPixel(double x, double y, double& row, double& col) const
{
    const double half = req_.grid / 2.0;
    col = x / pixelM_ + half;
    row = half - y / pixelM_;
}

LatLon PatchGeometry::xyToLatLon(double x, double y) const
{
    const double e = x * ux_e_ + y * uy_e_;
    const double n = x * ux_n_ + y * uy_n_;
    double lat = 0, lon = 0;
    aeqd().Reverse(req_.center.latDeg, req_.center.lonDeg, e, n, lat, lon);
    return {lat, wrapLon(lon)};
}

void PatchGeometry::latLonToXY(LatLon p, double& x, double& y) const
{
    double e = 0, n = 0;
    aeqd().Forward(req_.center.latDeg, req_.center.lonDeg, p.latDeg, p.lonDeg, e, n);
    // (x, y) from (e, n): the frame is orthonormal, so project on its unit vectors.
    x = e * ux_e_ + n * ux_n_;
    y = e * uy_e_ + n * uy_n_;
}

LatLon PatchGeometry::pixelToLatLon(double row, double col) const
{
    double x = 0, y = 0;
    pixelToXY(row, col, x, y);
    return xyToLatLon(x, y);
}

void PatchGeometry::latLonToPixel(LatLon p, double& row, double& col) const
{
    double x = 0, y = 0;
    latLonToXY(p, x, y);
    xyToPixel(x, y, row, col);
}

double PatchGeometry::groundRangeOfRowM(int row) const
{
    double x = 0, y = 0;
    pixelToXY(row + 0.5, req_.grid / 2.0, x, y);
    if (rangeM_ < 1.0) return std::abs(y);
    return rangeM_ + y;
}

double PatchGeometry::groundRangeM(int row, int col) const
{
    return geodesicInverse(req_.ownship.position, pixelToLatLon(row + 0.5, col + 0.5)).distanceM;
}

double PatchGeometry::crossRangeOfColumnM(int col) const { return (col + 0.5 - req_.grid / 2.0) * pixelM_; }

double PatchGeometry::effectiveRadiusM(const EarthModel& earth) const { return earth.kFactor * gaussianRadiusM(req_.center.latDeg); }

double PatchGeometry::depressionDeg(double s, double h, const EarthModel& earth) const
{
    const double H = radarAltM();
    if (!earth.curved) return std::atan2(H - h, s) * kRadToDeg;
    // Radar at (0, Re + H), target at ((Re + h) sin t, (Re + h) cos t), t = s / Re: exact in the
    // effective-earth plane, no small-angle approximation.
    const double Re = effectiveRadiusM(earth);
    const double t = s / Re;
    const double dx = (Re + h) * std::sin(t);
    const double dy = (Re + h) * std::cos(t) - (Re + H);
    return std::atan2(-dy, dx) * kRadToDeg;
}

double PatchGeometry::grazingDeg(double s, double h, const EarthModel& earth) const
{
    const double dep = depressionDeg(s, h, earth);
    if (!earth.curved) return dep;
    return dep - s / effectiveRadiusM(earth) * kRadToDeg;
}

} // namespace sarsnap::core
