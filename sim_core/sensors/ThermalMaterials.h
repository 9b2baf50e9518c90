#pragma once
// The thermal table (resources/thermal.json): per surface material its solar albedo, thermal
// emissivity, conductivity and volumetric heat capacity, evaporative fraction, and the water
// and melting-snow rules. Editable like the reflectivity tables; its sources are cited in it.
#include <limits>
#include <map>
#include <string>

namespace sarsnap::core {

struct ThermalMaterial {
    std::string name;
    double albedo = 0.25;          ///< broadband solar reflectance, 0..1 (absorptivity 1 - albedo)
    double emissivity = 0.94;      ///< thermal-infrared emissivity, 0..1
    double conductivityWmK = 0.4;  ///< k, W/(m K)
    double heatCapacityJm3K = 1.28e6; ///< rho c, J/(m^3 K) (the file gives MJ/(m^3 K))
    double evaporativeFraction = 0; ///< of the positive net radiation, 0..1
    bool water = false;            ///< held near the daily mean air temperature
    double waterSwingK = 1.0;      ///< half the water's diurnal range, kelvin
    double waterLagH = 3.0;        ///< its maximum lags the air's (15:00 solar) by this, hours
    double maxTempK = std::numeric_limits<double>::infinity(); ///< surface clamp (melting snow: 273.15)
};

class ThermalTable {
public:
    /// Throws InputError naming the file and field (missing value, out of range).
    static ThermalTable load(const std::string& path);
    static ThermalTable loadDefault(); ///< resources/thermal.json
    /// The entry of a scene material, or the "default" entry; InputError naming the file when
    /// neither exists.
    const ThermalMaterial& forMaterial(const std::string& name) const;
    const std::string& path() const { return path_; }

private:
    std::map<std::string, ThermalMaterial> byName_;
    std::string path_;
};

} // namespace sarsnap::core
