#pragma once
// The geometry of one SAR patch: a square of side scaleNmi centred on a WGS84 point, gridded
// N x N, oriented line-of-sight up from the ownship (far range at row 0, near range at row N-1).
//
// Frame: an azimuthal equidistant projection centred on the patch centre (GeographicLib), so
// distances and azimuths from the centre are exact geodesics, at any latitude and across the
// antimeridian. Patch coordinates, metres: x = cross-range (to the right looking away from the
// radar, increasing with column), y = range offset from the centre (away from the radar,
// decreasing with row). Pixel (row, col) has its centre at x = (col + 0.5 - N/2) p and
// y = (N/2 - row - 0.5) p, p = side / N.
#include "base/Geo.h"
#include "base/Ownship.h"

#include <memory>
#include <string>

namespace sarsnap::core {

/// Limits a request is checked against (settings, not literals buried in code).
struct GeometryLimits {
    double maxRangeNmi = 40.0; ///< ground range ownship -> patch centre; the report's 40 nmi
    int minGrid = 64;
    int maxGrid = 4096;
    double minScaleNmi = 0.05;
    double maxScaleNmi = 10.0;
};

/// The report's three scales (field of view side, nautical miles).
inline constexpr double kReportScalesNmi[3] = {0.65, 1.3, 2.6};

struct PatchRequest {
    LatLon center;
    double scaleNmi = 1.3;
    int grid = 256;
    Ownship ownship;
};

/// Earth model for depression and grazing angles.
struct EarthModel {
    bool curved = true;         ///< false: the report's flat earth
    double kFactor = 4.0 / 3.0; ///< effective-radius factor for radar refraction (4/3 earth)
};

class PatchGeometry {
public:
    /// Validates the request (grid, scale, range, altitude) and builds the frame. Throws
    /// InputError naming the offending value.
    PatchGeometry(const PatchRequest& request, const GeometryLimits& limits = {});

    const PatchRequest& request() const { return req_; }
    int grid() const { return req_.grid; }
    double sideM() const { return sideM_; }
    double pixelSizeM() const { return pixelM_; }

    /// Azimuth of the line of sight (away from the radar) at the patch centre, degrees true.
    double losAzimuthDeg() const { return losAzDeg_; }
    /// Azimuth from the ownship to the patch centre, at the ownship, degrees true.
    double bearingFromOwnshipDeg() const { return bearingDeg_; }
    /// Ground range ownship -> patch centre along the geodesic, metres.
    double centerRangeM() const { return rangeM_; }
    /// Squint: angle between line of sight and heading folded into 0..90 (90 broadside, looking
    /// aft mirrors looking forward), degrees.
    double squintDeg() const { return squintDeg_; }
    /// Radar altitude, metres above mean sea level.
    double radarAltM() const { return req_.ownship.altFt * 0.3048; }
    /// Radar position in patch coordinates (metres).
    double radarX() const { return radarX_; }
    double radarY() const { return radarY_; }

    /// Unit vectors of the patch axes in the local (east, north) plane at the centre: x to the
    /// right of the line of sight, y along it (away from the radar).
    struct Axes {
        double xEast, xNorth, yEast, yNorth;
    };
    Axes axes() const { return {ux_e_, ux_n_, uy_e_, uy_n_}; }

    /// Patch coordinates (metres) of a fractional pixel position (pixel centres at +0.5).
    void pixelToXY(double row, double col, double& x, double& y) const;
    void xyToPixel(double x, double y, double& row, double& col) const;
    /// WGS84 of a fractional pixel position (pixel centres at +0.5), and the inverse.
    LatLon pixelToLatLon(double row, double col) const;
    void latLonToPixel(LatLon p, double& row, double& col) const;
    LatLon xyToLatLon(double x, double y) const;
    void latLonToXY(LatLon p, double& x, double& y) const;

    /// Ground range from the ownship to the centre of `row` at the centre column, metres
    /// (exact: that point lies on the ownship -> centre geodesic).
    double groundRangeOfRowM(int row) const;
    /// Ground range from the ownship to any pixel centre (geodesic), metres.
    double groundRangeM(int row, int col) const;
    /// Cross-range of a column centre from the patch centre line, metres.
    double crossRangeOfColumnM(int col) const;

    /// Depression angle (below the radar's horizontal) to a point at ground range s metres with
    /// terrain elevation h metres, degrees; and the grazing angle at that point (above its local
    /// horizontal), which on a curved earth is the depression minus the earth-centre angle s/(kR).
    double depressionDeg(double groundRangeM, double elevationM, const EarthModel& earth) const;
    double grazingDeg(double groundRangeM, double elevationM, const EarthModel& earth) const;
    /// Effective earth radius (k times the Gaussian radius at the patch centre), metres.
    double effectiveRadiusM(const EarthModel& earth) const;
    /// Twice the effective radius, or 0 on a flat earth: the `twoRe` of depressionTangent.
    double twoEffectiveRadiusM(const EarthModel& earth) const { return earth.curved ? 2.0 * effectiveRadiusM(earth) : 0.0; }

private:
    PatchRequest req_;
    double sideM_ = 0, pixelM_ = 0;
    double losAzDeg_ = 0, bearingDeg_ = 0, rangeM_ = 0, squintDeg_ = 0;
    double radarX_ = 0, radarY_ = 0;
    double ux_e_ = 0, ux_n_ = 0, uy_e_ = 0, uy_n_ = 0; // unit vectors of x and y in (east, north)
};

/// A patch of side `scaleNmi` and `grid` pixels centred on `centre`, seen from an ownship placed
/// `rangeNmi` from it along the geodesic whose bearing at the ownship is `bearingDeg` (true, ownship
/// to centre), at `altFt` MSL, flying `headingDeg` true.
PatchRequest patchAtRangeBearing(LatLon centre, double scaleNmi, int grid, double rangeNmi, double bearingDeg, double altFt,
                                 double headingDeg);

/// Squint folded into 0..90 degrees from a line-of-sight azimuth and a heading.
double foldSquintDeg(double losAzimuthDeg, double headingDeg);

} // namespace sarsnap::core
