#pragma once
// The sun's position from date, time and place: NOAA's solar-position algorithm (the NOAA Global
// Monitoring Division's "General Solar Position Calculations" / solar calculator spreadsheet,
// after Meeus, "Astronomical Algorithms", 1991), good to about 0.01 degree for 1800..2100,
// with NOAA's standard-atmosphere refraction correction of the elevation.
#include <cstdint>
#include <string>

namespace sarsnap::core {

/// An instant as seconds since 1970-01-01T00:00:00 UTC (no leap seconds, like POSIX time).
struct UtcTime {
    double unixSeconds = 0;
};

/// Parses ISO 8601 "YYYY-MM-DDTHH:MM[:SS[.fff]]" followed by "Z" (UTC), "+HH:MM"/"-HH:MM" (an
/// offset from UTC), or nothing: then it is local mean solar time at `lonDeg` (offset lon / 15 h),
/// the "local" time a patch has without a time-zone database. Throws InputError naming `field`.
UtcTime parseIsoTime(const std::string& text, double lonDeg, const std::string& field);
/// "YYYY-MM-DDTHH:MM:SSZ".
std::string formatIsoUtc(UtcTime t);

struct SolarPosition {
    double azimuthDeg = 0;            ///< degrees true, clockwise from north, 0..360
    double elevationDeg = 0;          ///< apparent (refracted) elevation above the horizon, degrees
    double elevationGeometricDeg = 0; ///< without refraction, degrees
    double declinationDeg = 0;        ///< apparent declination, degrees
    double equationOfTimeMin = 0;     ///< apparent minus mean solar time, minutes
    double earthSunAu = 1;            ///< Earth-sun distance, astronomical units
    /// UTC hour of solar noon at the longitude, hours 0..24 (for the day of the instant).
    double solarNoonUtcHours = 12;
};

/// NOAA's algorithm at WGS84 latitude/longitude (degrees, east positive).
SolarPosition solarPosition(UtcTime t, double latDeg, double lonDeg);

} // namespace sarsnap::core
