#include "sensors/ThermalMaterials.h"

#include "base/JsonUtil.h"
#include "base/Resources.h"

namespace sarsnap::core {

ThermalTable ThermalTable::load(const std::string& path)
{
    ThermalTable t;
    t.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField mats = JsonField(doc, path)["materials"];
    if (!mats.isObject() || mats.raw().empty()) mats.fail("must be a non-empty object of materials");
    for (const std::string& key : mats.keys()) {
        const JsonField m = mats[key];
        ThermalMaterial tm;
        tm.name = key;
        auto get = [&](const char* field, double lo, double hi, double& out) {
            out = m[field].num();
            if (!(out >= lo && out <= hi)) m[field].fail("must be " + std::to_string(lo) + ".." + std::to_string(hi));
        };
        get("albedo", 0, 1, tm.albedo);
        get("emissivity", 0.01, 1, tm.emissivity);
        tm.water = m.boolOr("water", false);
        if (tm.water) {
            tm.waterSwingK = m.numOr("waterSwingK", tm.waterSwingK);
            tm.waterLagH = m.numOr("waterLagH", tm.waterLagH);
            if (!(tm.waterSwingK >= 0 && tm.waterSwingK <= 20)) m["waterSwingK"].fail("must be 0..20 K");
            if (!(tm.waterLagH >= 0 && tm.waterLagH <= 24)) m["waterLagH"].fail("must be 0..24 h");
        } else {
            get("conductivityWmK", 0.01, 500, tm.conductivityWmK);
            double mj = 0;
            get("heatCapacityMJm3K", 0.01, 10, mj);
            tm.heatCapacityJm3K = mj * 1e6;
            tm.evaporativeFraction = m.numOr("evaporativeFraction", 0.0);
            if (!(tm.evaporativeFraction >= 0 && tm.evaporativeFraction <= 1)) m["evaporativeFraction"].fail("must be 0..1");
        }
        if (m.has("maxTempK")) get("maxTempK", 150, 400, tm.maxTempK);
        t.byName_[key] = tm;
    }
    return t;
}

ThermalTable ThermalTable::loadDefault() { return load(resourcePath("thermal.json")); }

const ThermalMaterial& ThermalTable::forMaterial(const std::string& name) const
{
    auto it = byName_.find(name);
    if (it == byName_.end()) it = byName_.find("default");
    if (it == byName_.end())
        throw InputError(describe(path_, "materials." + name, "no entry for this scene material and no 'default' entry"));
    return it->second;
}

} // namespace sarsnap::core
