#pragma once
// The thermal table (resources/thermal.json): per surface material its solar albedo, thermal
// emissivity, conductivity and volumetric heat capacity, evaporative fraction, and the water
// and melting-snow rules. Editable like the reflectivity tables; its sources are cited in it.
#include "base/JsonUtil.h"

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace sarsnap::core {

struct ThermalMaterial {
    std::string name;
    double albedo = 0.25;                                      ///< broadband solar reflectance, 0..1 (absorptivity 1 - albedo)
    double emissivity = 0.94;                                  ///< thermal-infrared emissivity, 0..1
    double conductivityWmK = 0.4;                              ///< k, W/(m K)
    double heatCapacityJm3K = 1.28e6;                          ///< rho c, J/(m^3 K) (the file gives MJ/(m^3 K))
    double evaporativeFraction = 0;                            ///< of the positive net radiation, 0..1
    bool water = false;                                        ///< held near the daily mean air temperature
    double waterSwingK = 1.0;                                  ///< half the water's diurnal range, kelvin
    double waterLagH = 3.0;                                    ///< its maximum lags the air's (15:00 solar) by this, hours
    double maxTempK = std::numeric_limits<double>::infinity(); ///< surface clamp (melting snow: 273.15)
};

/// One material entry in the file's format ("materials.NAME": albedo, emissivity, and
/// conductivityWmK, heatCapacityMJm3K, evaporativeFraction for solids or water, waterSwingK,
/// waterLagH for water; maxTempK optional). Unknown keys and out-of-range values are refused with
/// an InputError naming the file and field. The request's environment.thermal overrides use it.
ThermalMaterial parseThermalMaterial(const JsonField& entry, const std::string& name);
/// The entry in that format (heat capacity in MJ/(m^3 K)): parseThermalMaterial gives it back.
Json thermalMaterialJson(const ThermalMaterial& m);
/// Every range problem of `m` ("FIELD.albedo: 1.5 is not allowed: must be 0..1"), for entries
/// made in memory (the workbench) as well as read.
std::vector<std::string> thermalMaterialProblems(const ThermalMaterial& m, const std::string& field);

class ThermalTable {
public:
    /// Throws InputError naming the file and field (missing value, out of range).
    static ThermalTable load(const std::string& path);
    static ThermalTable loadDefault(); ///< resources/thermal.json
    /// The entry of a scene material, or the "default" entry; InputError naming the file when
    /// neither exists.
    const ThermalMaterial& forMaterial(const std::string& name) const;
    const std::string& path() const { return path_; }
    /// Every entry by material name (the file's order is not kept: names sorted).
    const std::map<std::string, ThermalMaterial>& entries() const { return byName_; }
    /// A copy with `overrides` in place of (or beside) the file's entries.
    ThermalTable withOverrides(const std::map<std::string, ThermalMaterial>& overrides) const;

private:
    std::map<std::string, ThermalMaterial> byName_;
    std::string path_;
};

} // namespace sarsnap::core
