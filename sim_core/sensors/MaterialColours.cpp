#include "sensors/MaterialColours.h"

#include "base/JsonUtil.h"
#include "base/Resources.h"

namespace sarsnap::core {

ColourTable ColourTable::load(const std::string& path)
{
    ColourTable t;
    t.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField cols = JsonField(doc, path)["colours"];
    if (!cols.isObject() || cols.raw().empty()) cols.fail("must be a non-empty object of colours");
    for (const std::string& key : cols.keys()) {
        const JsonField c = cols[key];
        if (c.size() != 3) c.fail("needs three values (sRGB red, green, blue 0..255)");
        std::array<unsigned char, 3> rgb{};
        for (std::size_t i = 0; i < 3; ++i) {
            const int v = c[i].integer();
            if (v < 0 || v > 255) c[i].fail("must be 0..255, got " + std::to_string(v));
            rgb[i] = static_cast<unsigned char>(v);
        }
        t.byName_[key] = rgb;
    }
    return t;
}

ColourTable ColourTable::loadDefault() { return load(resourcePath("colours.json")); }

const ColourTable& ColourTable::defaults()
{
    static const ColourTable table = loadDefault();
    return table;
}

std::array<unsigned char, 3> ColourTable::forMaterial(const std::string& name) const
{
    auto it = byName_.find(name);
    if (it == byName_.end()) it = byName_.find("default");
    if (it == byName_.end()) throw InputError(describe(path_, "colours." + name, "no colour for this scene material and no 'default'"));
    return it->second;
}

} // namespace sarsnap::core
