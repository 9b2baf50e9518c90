#pragma once
// The forcing of the surface energy balance over one day at one place: sun (NOAA position,
// clear-sky irradiance with a cloud term), air temperature, sky long-wave radiation.
#include "sensors/Environment.h"
#include "sensors/SolarPosition.h"

#include <vector>

namespace sarsnap::core {

inline constexpr double kStefanBoltzmann = 5.670374419e-8; ///< W/(m^2 K^4)
inline constexpr double kSolarConstantWm2 = 1361.0;        ///< at 1 AU (Kopp & Lean 2011)

/// Saturation vapour pressure over water, hPa, at tC degrees Celsius (Magnus form, Alduchov &
/// Eskridge 1996: 6.1094 exp(17.625 T / (T + 243.04))).
double saturationVapourPressureHpa(double tC);
/// Clear-sky emissivity by Brunt (1932), eps = 0.52 + 0.065 sqrt(e), e the vapour pressure in hPa,
/// with the cloud term of Bolz (1949), eps (1 + 0.22 C^2), at most 1.
double skyEmissivity(double airK, double humidityPct, double cloud);

struct SolarIrradiance {
    double directNormalWm2 = 0;      ///< on a plane facing the sun
    double diffuseHorizontalWm2 = 0; ///< from the sky on a horizontal plane
    double globalHorizontalWm2 = 0;  ///< direct on the horizontal + diffuse
};
/// Clear sky: air mass of Kasten & Young (1989), direct beam 1361/r^2 x 0.7^(AM^0.678) (Meinel &
/// Meinel 1976), clear-sky diffuse on the horizontal a tenth of the beam's horizontal part; cloud C: beam x (1 - C), global x (1 - 0.75 C^3.4) (Kasten & Czeplak 1980), the
/// rest diffuse. Zero below the horizon.
SolarIrradiance solarIrradiance(double elevationDeg, double earthSunAu, double cloud);

/// Air temperature, kelvin: mean + swing/2 cos(2 pi (h - 15) / 24), h the local solar hour.
double airTemperatureK(const Environment& env, double solarHour);

struct ForcingStep {
    double sunE = 0, sunN = 0, sunU = -1; ///< unit vector to the sun (east, north, up)
    double directNormalWm2 = 0, diffuseHorizontalWm2 = 0, globalHorizontalWm2 = 0;
    double airK = 293.15;      ///< air temperature
    double skyLongwaveWm2 = 0; ///< downwelling long wave on a horizontal plane, eps_sky sigma Ta^4
    double skyEmissivity = 0.8;
    double solarHour = 0; ///< local apparent solar time, hours
};

/// One day of forcing at a fixed step, periodic (the spin-up repeats it).
struct DayForcing {
    double dayStartUnixS = 0;       ///< local mean solar midnight (UTC seconds)
    double stepS = 120;             ///< seconds between steps
    std::vector<ForcingStep> steps; ///< 86400 / stepS of them
    double meanAirK = 293.15;       ///< daily mean air temperature
    double deepK = 293.15;          ///< temperature held at the bottom of the subsurface column
    double windMs = 3;
};

/// Local mean solar midnight starting the day that holds `t` at longitude lonDeg.
double localDayStartUnixS(UtcTime t, double lonDeg);
/// The forcing of the local solar day holding `t` at (latDeg, lonDeg).
DayForcing buildDayForcing(const Environment& env, UtcTime t, double latDeg, double lonDeg, double stepS = 120);

} // namespace sarsnap::core
