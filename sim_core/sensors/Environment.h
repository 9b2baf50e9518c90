#pragma once
// The environment the visual and IR sensors see: date and time, air, humidity, wind, cloud and
// the IR band (request JSON "environment"), and which sensors a request asks for ("sensors").
#include "sensors/ThermalMaterials.h"

#include <map>
#include <string>

namespace sarsnap::core {

enum class IrBand { Lwir, Mwir };

struct Environment {
    /// ISO 8601 date and time: "2026-06-21T14:00Z" (UTC), "...+02:00" (an offset), or no zone for
    /// the patch's local mean solar time (sensors/SolarPosition.h).
    std::string time = "2026-06-21T14:00";
    double airTempC = 20;       ///< daily mean air temperature, degrees Celsius
    double airSwingK = 10;      ///< diurnal range of the air temperature (max - min), kelvin
    double humidityPct = 50;    ///< relative humidity, percent
    double windMs = 3;          ///< wind speed at about 2 m, metres per second
    double cloud = 0;           ///< cloud cover fraction 0 (clear) .. 1 (overcast)
    IrBand band = IrBand::Lwir; ///< 8-12 um (lwir) or 3-5 um (mwir)
    /// Thermal-table entries in place of resources/thermal.json's, by material name (request
    /// JSON environment.thermal, in that file's format; the experimenter's IR edits).
    std::map<std::string, ThermalMaterial> thermal;
};

/// "lwir" / "mwir"; parseBand throws InputError naming `field`.
const char* bandName(IrBand b);
IrBand parseBand(const std::string& s, const std::string& field);
/// Band limits, micrometres.
void bandLimitsUm(IrBand b, double& fromUm, double& toUm);

/// The day and night presets: the same date at 14:00 or 02:00 local mean solar time, clear sky.
/// `preset` is "day" or "night" (else InputError naming `field`).
Environment environmentPreset(const std::string& preset, const Environment& base, const std::string& field);

struct SensorSet {
    bool sar = true, visual = false, ir = false;
};
/// "sar,visual,ir" (any non-empty subset, comma separated); InputError naming `field` otherwise.
SensorSet parseSensors(const std::string& list, const std::string& field);
std::string sensorsText(const SensorSet& s);

} // namespace sarsnap::core
