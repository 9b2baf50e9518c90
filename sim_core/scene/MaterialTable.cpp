#include "scene/MaterialTable.h"

#include "base/JsonUtil.h"
#include "base/Resources.h"

namespace sarsnap::core {

MaterialTable MaterialTable::load(const std::string& materialsPath, const std::string& reflectivityPath)
{
    MaterialTable t;
    t.materialsPath_ = materialsPath;
    t.reflectivityPath_ = reflectivityPath;

    const Json rdoc = readJsonFile(reflectivityPath);
    const JsonField refl = JsonField(rdoc, reflectivityPath)["reflectivity8bit"];
    if (refl.size() != 32) refl.fail("needs exactly 32 entries (one per 5-bit index), got " + std::to_string(refl.size()));
    for (std::size_t i = 0; i < 32; ++i) {
        const int v = refl[i].integer();
        if (v < 0 || v > 255) refl[i].fail("8-bit reflectivity must be 0..255, got " + std::to_string(v));
        t.reflectivity_[i] = static_cast<std::uint8_t>(v);
    }

    const Json mdoc = readJsonFile(materialsPath);
    const JsonField root(mdoc, materialsPath);
    const JsonField mats = root["materials"];
    if (!mats.isObject() || mats.raw().empty()) mats.fail("must be a non-empty object of materials");
    for (const std::string& key : mats.keys()) {
        const JsonField m = mats[key];
        Material mat;
        mat.name = key;
        mat.reflectivityIndex = m["reflectivityIndex"].integer();
        if (mat.reflectivityIndex < 0 || mat.reflectivityIndex > 31)
            m["reflectivityIndex"].fail("must be a 5-bit index 0..31, got " + std::to_string(mat.reflectivityIndex));
        mat.water = m.boolOr("water", false);
        if (m.has("texture")) {
            const JsonField tex = m["texture"];
            mat.textureAmplitude = tex.numOr("amplitude", 0.0);
            mat.textureWavelengthM = tex.numOr("wavelengthM", 20.0);
            if (mat.textureAmplitude < 0 || mat.textureAmplitude > 1) tex["amplitude"].fail("must be 0..1");
            if (mat.textureWavelengthM <= 0) tex["wavelengthM"].fail("must be > 0");
        }
        t.byName_[mat.name] = static_cast<int>(t.materials_.size());
        t.materials_.push_back(mat);
    }
    const std::string dflt = root.strOr("defaultMaterial", t.materials_.front().name);
    t.defaultMaterial_ = t.find(dflt);
    if (t.defaultMaterial_ < 0) root["defaultMaterial"].fail("unknown material '" + dflt + "'");
    t.seaMaterial_ = t.find("sea");
    if (t.seaMaterial_ < 0) t.seaMaterial_ = t.find("water");
    if (t.seaMaterial_ < 0) root["materials"].fail("needs a 'sea' or 'water' material for the sea rule");
    return t;
}

MaterialTable MaterialTable::loadDefault() { return load(resourcePath("materials.json"), resourcePath("reflectivity.json")); }

int MaterialTable::find(const std::string& name) const
{
    auto it = byName_.find(name);
    return it == byName_.end() ? -1 : it->second;
}

} // namespace sarsnap::core
