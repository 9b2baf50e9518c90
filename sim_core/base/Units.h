#pragma once
// Unit conversions. Names carry units wherever they can be confused (rangeNmi, altFt, heightM).

namespace sarsnap::core {

inline constexpr double kMetresPerNmi = 1852.0; ///< international nautical mile
inline constexpr double kMetresPerFt = 0.3048;  ///< international foot
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double nmiToM(double nmi) { return nmi * kMetresPerNmi; }
inline constexpr double mToNmi(double m) { return m / kMetresPerNmi; }
inline constexpr double ftToM(double ft) { return ft * kMetresPerFt; }
inline constexpr double mToFt(double m) { return m / kMetresPerFt; }

} // namespace sarsnap::core
