#include "sensors/SolarPosition.h"

#include "base/Error.h"
#include "base/Units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

namespace sarsnap::core {

namespace {

/// Days from 1970-01-01 of a proleptic Gregorian date (Howard Hinnant's days_from_civil).
long long daysFromCivil(long long y, unsigned m, unsigned d)
{
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civilFromDays(long long z, int& y, unsigned& m, unsigned& d)
{
    z += 719468;
    const long long era = (z >= 0 ? z : z - 146096) / 146097;
    const unsigned doe = static_cast<unsigned>(z - era * 146097);
    const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const unsigned mp = (5 * doy + 2) / 153;
    d = doy - (153 * mp + 2) / 5 + 1;
    m = mp < 10 ? mp + 3 : mp - 9;
    y = static_cast<int>(static_cast<long long>(yoe) + era * 400 + (m <= 2));
}

double deg(double rad) { return rad * kRadToDeg; }
double rad(double d) { return d * kDegToRad; }

} // namespace

UtcTime parseIsoTime(const std::string& text, double lonDeg, const std::string& field)
{
    static const std::regex re(R"(^(\d{4})-(\d{2})-(\d{2})[T ](\d{2}):(\d{2})(?::(\d{2}(?:\.\d+)?))?(Z|[+-]\d{2}:?\d{2})?$)");
    std::smatch m;
    auto bad = [&](const std::string& why) -> UtcTime {
        throw InputError(describe("request", field,
                                  "'" + text + "' " + why +
                                      " (ISO 8601: YYYY-MM-DDTHH:MM[:SS] then Z, +HH:MM, or nothing for the "
                                      "patch's local mean solar time)"));
    };
    if (!std::regex_match(text, m, re)) return bad("is not a date and time");
    const int y = std::stoi(m[1]), mo = std::stoi(m[2]), d = std::stoi(m[3]), h = std::stoi(m[4]), mi = std::stoi(m[5]);
    const double s = m[6].matched ? std::stod(m[6]) : 0.0;
    if (y < 1800 || y > 2200) return bad("is outside the years 1800..2200 the solar algorithm covers");
    static const int mdays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    if (mo < 1 || mo > 12 || d < 1 || d > mdays[mo - 1] || (mo == 2 && d == 29 && !leap)) return bad("is not a calendar date");
    if (h > 23 || mi > 59 || s >= 60) return bad("is not a time of day");
    double offsetH = lonDeg / 15.0; // local mean solar time
    if (m[7].matched) {
        const std::string z = m[7];
        if (z == "Z") offsetH = 0;
        else {
            const std::string digits = z.substr(1);
            const int oh = std::stoi(digits.substr(0, 2)), om = std::stoi(digits.substr(digits.size() - 2));
            if (oh > 14 || om > 59) return bad("has a UTC offset beyond +-14:00");
            offsetH = (z[0] == '-' ? -1 : 1) * (oh + om / 60.0);
        }
    }
    const double local = static_cast<double>(daysFromCivil(y, mo, d)) * 86400.0 + h * 3600.0 + mi * 60.0 + s;
    return {local - offsetH * 3600.0};
}

std::string formatIsoUtc(UtcTime t)
{
    const double sec = std::floor(t.unixSeconds + 0.5);
    const long long days = static_cast<long long>(std::floor(sec / 86400.0));
    const long long rest = static_cast<long long>(sec) - days * 86400;
    int y = 0;
    unsigned m = 0, d = 0;
    civilFromDays(days, y, m, d);
    char buf[64]; // the longest the format can give (59 with any int and long long), so never truncated
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, rest / 3600, (rest / 60) % 60, rest % 60);
    return buf;
}

SolarPosition solarPosition(UtcTime t, double latDeg, double lonDeg)
{
    // The NOAA spreadsheet's columns, in its order (names kept so it can be checked line by line).
    const double jd = t.unixSeconds / 86400.0 + 2440587.5; // Julian day
    const double jc = (jd - 2451545.0) / 36525.0;          // Julian century
    const double geomMeanLong = std::fmod(280.46646 + jc * (36000.76983 + jc * 0.0003032), 360.0);
    const double geomMeanAnom = 357.52911 + jc * (35999.05029 - 0.0001537 * jc);
    const double ecc = 0.016708634 - jc * (0.000042037 + 0.0000001267 * jc);
    const double eqCtr = std::sin(rad(geomMeanAnom)) * (1.914602 - jc * (0.004817 + 0.000014 * jc)) +
                         std::sin(rad(2 * geomMeanAnom)) * (0.019993 - 0.000101 * jc) + std::sin(rad(3 * geomMeanAnom)) * 0.000289;
    const double trueLong = geomMeanLong + eqCtr;
    const double trueAnom = geomMeanAnom + eqCtr;
    const double radVector = (1.000001018 * (1 - ecc * ecc)) / (1 + ecc * std::cos(rad(trueAnom)));
    const double omega = 125.04 - 1934.136 * jc;
    const double appLong = trueLong - 0.00569 - 0.00478 * std::sin(rad(omega));
    const double meanObliq = 23 + (26 + (21.448 - jc * (46.815 + jc * (0.00059 - jc * 0.001813))) / 60) / 60;
    const double obliqCorr = meanObliq + 0.00256 * std::cos(rad(omega));
    const double declin = deg(std::asin(std::sin(rad(obliqCorr)) * std::sin(rad(appLong))));
    const double vy = std::tan(rad(obliqCorr / 2)) * std::tan(rad(obliqCorr / 2));
    const double eqTime = 4 * deg(vy * std::sin(2 * rad(geomMeanLong)) - 2 * ecc * std::sin(rad(geomMeanAnom)) +
                                  4 * ecc * vy * std::sin(rad(geomMeanAnom)) * std::cos(2 * rad(geomMeanLong)) -
                                  0.5 * vy * vy * std::sin(4 * rad(geomMeanLong)) - 1.25 * ecc * ecc * std::sin(2 * rad(geomMeanAnom)));
    const double dayFracUtc = std::fmod(t.unixSeconds / 86400.0, 1.0) + (t.unixSeconds < 0 ? 1.0 : 0.0);
    const double trueSolarTimeMin = std::fmod(dayFracUtc * 1440 + eqTime + 4 * lonDeg + 1440.0 * 4, 1440.0);
    const double hourAngle = trueSolarTimeMin / 4 < 0 ? trueSolarTimeMin / 4 + 180 : trueSolarTimeMin / 4 - 180;
    const double phi = rad(latDeg), dec = rad(declin), ha = rad(hourAngle);
    const double cosZen = std::clamp(std::sin(phi) * std::sin(dec) + std::cos(phi) * std::cos(dec) * std::cos(ha), -1.0, 1.0);
    const double zenith = deg(std::acos(cosZen));
    // Azimuth clockwise from north (the spreadsheet's formula, with atan2 for the poles).
    const double az =
        std::fmod(deg(std::atan2(std::sin(ha), std::cos(ha) * std::sin(phi) - std::tan(dec) * std::cos(phi))) + 180.0 + 360.0, 360.0);
    const double elev = 90 - zenith;
    double refr = 0; // NOAA's approximate atmospheric refraction, degrees
    if (elev <= 85) {
        const double te = std::tan(rad(elev));
        if (elev > 5) refr = 58.1 / te - 0.07 / (te * te * te) + 0.000086 / std::pow(te, 5);
        else if (elev > -0.575) refr = 1735 + elev * (-518.2 + elev * (103.4 + elev * (-12.79 + elev * 0.711)));
        else refr = -20.772 / te;
        refr /= 3600;
    }
    SolarPosition p;
    p.azimuthDeg = az;
    p.elevationGeometricDeg = elev;
    p.elevationDeg = elev + refr;
    p.declinationDeg = declin;
    p.equationOfTimeMin = eqTime;
    p.earthSunAu = radVector;
    p.solarNoonUtcHours = (720 - 4 * lonDeg - eqTime) / 60.0;
    return p;
}

} // namespace sarsnap::core
