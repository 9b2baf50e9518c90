#include "sar/RadarModes.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "base/Resources.h"

namespace sarsnap::core {

RadarModeTable RadarModeTable::loadDefault() { return load(resourcePath("radar_modes.json")); }

RadarModeTable RadarModeTable::load(const std::string& path)
{
    RadarModeTable t;
    t.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField root(doc, path);
    const JsonField modes = root["modes"];
    for (const std::string& key : modes.keys()) { // keys() refuses a non-object (found by fuzzing)
        const JsonField m = modes[key];
        RadarMode rm;
        rm.name = key;
        rm.sigma = m["sigma"].num();
        if (rm.sigma < 0) m["sigma"].fail("must be >= 0");
        rm.threshold = m.numOr("threshold", -1.0);
        rm.description = m.strOr("description", "");
        t.modes_[rm.name] = rm;
    }
    t.default_ = root.strOr("defaultMode", t.modes_.empty() ? "" : t.modes_.begin()->first);
    if (!t.modes_.count(t.default_)) root["defaultMode"].fail("unknown mode '" + t.default_ + "'");
    return t;
}

RadarModeTable RadarModeTable::withValues(const std::map<std::string, RadarModeValues>& values) const
{
    RadarModeTable t = *this;
    for (const auto& [name, v] : values) {
        auto it = t.modes_.find(name);
        if (it == t.modes_.end()) {
            std::string known;
            for (const auto& [n, m] : modes_) known += (known.empty() ? "" : ", ") + n;
            throw InputError(describe("request", "radarModes." + name, "not a mode of the radar-mode table (known: " + known + ")"));
        }
        it->second.sigma = v.sigma;
        it->second.threshold = v.threshold;
    }
    return t;
}

const RadarMode& RadarModeTable::mode(const std::string& name) const
{
    auto it = modes_.find(name);
    if (it == modes_.end()) {
        std::string known;
        for (const auto& [n, m] : modes_) known += (known.empty() ? "" : ", ") + n;
        throw InputError(describe("request", "mode", "unknown radar mode '" + name + "' (known: " + known + ")"));
    }
    return it->second;
}

} // namespace sarsnap::core
