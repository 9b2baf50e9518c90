#include "sensors/Atmosphere.h"

#include "base/Units.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

double saturationVapourPressureHpa(double tC) { return 6.1094 * std::exp(17.625 * tC / (tC + 243.04)); }

double skyEmissivity(double airK, double humidityPct, double cloud)
{
    const double e = humidityPct / 100.0 * saturationVapourPressureHpa(airK - 273.15);
    const double clear = 0.52 + 0.065 * std::sqrt(std::max(0.0, e));
    return std::min(1.0, clear * (1 + 0.22 * cloud * cloud));
}

SolarIrradiance solarIrradiance(double elevationDeg, double earthSunAu, double cloud)
{
    SolarIrradiance s;
    if (elevationDeg <= 0) return s;
    const double mu = std::sin(elevationDeg * kDegToRad);
    const double am = 1.0 / (mu + 0.50572 * std::pow(6.07995 + elevationDeg, -1.6364));
    const double beamClear = kSolarConstantWm2 / (earthSunAu * earthSunAu) * std::pow(0.7, std::pow(am, 0.678));
    const double diffuseClear = 0.1 * beamClear * mu;
    const double globalClear = beamClear * mu + diffuseClear;
    s.directNormalWm2 = beamClear * (1 - cloud);
    s.globalHorizontalWm2 = globalClear * (1 - 0.75 * std::pow(cloud, 3.4));
    s.diffuseHorizontalWm2 = std::max(0.0, s.globalHorizontalWm2 - s.directNormalWm2 * mu);
    return s;
}

double airTemperatureK(const Environment& env, double solarHour)
{
    return env.airTempC + 273.15 + 0.5 * env.airSwingK * std::cos(2 * kPi * (solarHour - 15.0) / 24.0);
}

double localDayStartUnixS(UtcTime t, double lonDeg)
{
    const double off = lonDeg / 15.0 * 3600.0;
    return std::floor((t.unixSeconds + off) / 86400.0) * 86400.0 - off;
}

DayForcing buildDayForcing(const Environment& env, UtcTime t, double latDeg, double lonDeg, double stepS)
{
    DayForcing f;
    f.stepS = stepS;
    f.dayStartUnixS = localDayStartUnixS(t, lonDeg);
    f.windMs = env.windMs;
    f.meanAirK = env.airTempC + 273.15;
    f.deepK = f.meanAirK;
    const int n = static_cast<int>(std::lround(86400.0 / stepS));
    f.steps.resize(n);
    for (int i = 0; i < n; ++i) {
        ForcingStep& s = f.steps[i];
        const UtcTime ti{f.dayStartUnixS + i * stepS};
        const SolarPosition sp = solarPosition(ti, latDeg, lonDeg);
        const double el = sp.elevationDeg * kDegToRad, az = sp.azimuthDeg * kDegToRad;
        s.sunE = std::cos(el) * std::sin(az);
        s.sunN = std::cos(el) * std::cos(az);
        s.sunU = std::sin(el);
        const SolarIrradiance irr = solarIrradiance(sp.elevationDeg, sp.earthSunAu, env.cloud);
        s.directNormalWm2 = irr.directNormalWm2;
        s.diffuseHorizontalWm2 = irr.diffuseHorizontalWm2;
        s.globalHorizontalWm2 = irr.globalHorizontalWm2;
        const double utcH = std::fmod((ti.unixSeconds / 3600.0), 24.0);
        s.solarHour = std::fmod(utcH + lonDeg / 15.0 + sp.equationOfTimeMin / 60.0 + 48.0, 24.0);
        s.airK = airTemperatureK(env, s.solarHour);
        s.skyEmissivity = skyEmissivity(s.airK, env.humidityPct, env.cloud);
        s.skyLongwaveWm2 = s.skyEmissivity * kStefanBoltzmann * std::pow(s.airK, 4);
    }
    return f;
}

} // namespace sarsnap::core
