#include "sensors/ThermalMaterials.h"

#include "base/JsonUtil.h"
#include "base/Error.h"
#include "base/Resources.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarsnap::core {

namespace {

struct Limit {
    const char* key;
    double lo, hi;
    const char* unit;
};
// One table of ranges for the file, the request's overrides and the workbench's editor.
constexpr Limit kAlbedo{"albedo", 0, 1, ""}, kEmissivity{"emissivity", 0.01, 1, ""}, kConductivity{"conductivityWmK", 0.01, 500, "W/(m K)"},
    kHeatCapacity{"heatCapacityMJm3K", 0.01, 10, "MJ/(m^3 K)"}, kEvaporative{"evaporativeFraction", 0, 1, ""},
    kSwing{"waterSwingK", 0, 20, "K"}, kLag{"waterLagH", 0, 24, "h"}, kMaxTemp{"maxTempK", 150, 400, "K"};

std::string num(double v)
{
    std::ostringstream o;
    o << v;
    return o.str();
}

void check(const Limit& l, double v, const std::string& field, std::vector<std::string>& out)
{
    if (!(v >= l.lo && v <= l.hi))
        out.push_back(field + "." + l.key + ": " + num(v) + " is not allowed: must be " + num(l.lo) + ".." + num(l.hi) +
                      (*l.unit ? std::string(" ") + l.unit : std::string()));
}

} // namespace

std::vector<std::string> thermalMaterialProblems(const ThermalMaterial& m, const std::string& field)
{
    std::vector<std::string> out;
    check(kAlbedo, m.albedo, field, out);
    check(kEmissivity, m.emissivity, field, out);
    if (m.water) {
        check(kSwing, m.waterSwingK, field, out);
        check(kLag, m.waterLagH, field, out);
    } else {
        check(kConductivity, m.conductivityWmK, field, out);
        check(kHeatCapacity, m.heatCapacityJm3K / 1e6, field, out);
        check(kEvaporative, m.evaporativeFraction, field, out);
    }
    if (std::isfinite(m.maxTempK) || std::isnan(m.maxTempK)) check(kMaxTemp, m.maxTempK, field, out);
    return out;
}

ThermalMaterial parseThermalMaterial(const JsonField& m, const std::string& name)
{
    if (!m.isObject()) m.fail("must be an object of thermal properties");
    static const std::vector<std::string> known = {
        "comment", "albedo",      "emissivity", "conductivityWmK", "heatCapacityMJm3K", "evaporativeFraction",
        "water",   "waterSwingK", "waterLagH",  "maxTempK"};
    for (const std::string& k : m.keys())
        if (std::find(known.begin(), known.end(), k) == known.end())
            m[k].fail("unknown field; known here: albedo, emissivity, conductivityWmK, heatCapacityMJm3K, evaporativeFraction, water, "
                      "waterSwingK, waterLagH, maxTempK");
    ThermalMaterial tm;
    tm.name = name;
    tm.albedo = m["albedo"].num();
    tm.emissivity = m["emissivity"].num();
    tm.water = m.boolOr("water", false);
    if (tm.water) {
        tm.waterSwingK = m.numOr("waterSwingK", tm.waterSwingK);
        tm.waterLagH = m.numOr("waterLagH", tm.waterLagH);
    } else {
        tm.conductivityWmK = m["conductivityWmK"].num();
        tm.heatCapacityJm3K = m["heatCapacityMJm3K"].num() * 1e6;
        tm.evaporativeFraction = m.numOr("evaporativeFraction", 0.0);
    }
    if (m.has("maxTempK")) tm.maxTempK = m["maxTempK"].num();
    // The first problem, in the file's words (file and field named by describe()).
    const std::vector<std::string> problems = thermalMaterialProblems(tm, m.path());
    if (!problems.empty()) throw InputError(describe(m.file(), "", problems.front()));
    return tm;
}

Json thermalMaterialJson(const ThermalMaterial& m)
{
    Json j = {{"albedo", m.albedo}, {"emissivity", m.emissivity}};
    if (m.water) {
        j["water"] = true;
        j["waterSwingK"] = m.waterSwingK;
        j["waterLagH"] = m.waterLagH;
    } else {
        j["conductivityWmK"] = m.conductivityWmK;
        j["heatCapacityMJm3K"] = m.heatCapacityJm3K / 1e6;
        j["evaporativeFraction"] = m.evaporativeFraction;
    }
    if (std::isfinite(m.maxTempK)) j["maxTempK"] = m.maxTempK;
    return j;
}

ThermalTable ThermalTable::load(const std::string& path)
{
    ThermalTable t;
    t.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField mats = JsonField(doc, path)["materials"];
    if (!mats.isObject() || mats.raw().empty()) mats.fail("must be a non-empty object of materials");
    for (const std::string& key : mats.keys()) t.byName_[key] = parseThermalMaterial(mats[key], key);
    return t;
}

ThermalTable ThermalTable::withOverrides(const std::map<std::string, ThermalMaterial>& overrides) const
{
    ThermalTable t = *this;
    for (const auto& [name, m] : overrides) {
        t.byName_[name] = m;
        t.byName_[name].name = name;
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
