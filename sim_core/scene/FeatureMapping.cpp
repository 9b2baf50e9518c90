#include "scene/FeatureMapping.h"

#include "base/JsonUtil.h"
#include "base/Resources.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace sarsnap::core {

void updateBounds(Feature& f)
{
    f.bbox = {1e9, 1e9, -1e9, -1e9};
    for (const auto& ring : f.rings)
        for (const LatLon& p : ring) {
            f.bbox[0] = std::min(f.bbox[0], p.lonDeg);
            f.bbox[1] = std::min(f.bbox[1], p.latDeg);
            f.bbox[2] = std::max(f.bbox[2], p.lonDeg);
            f.bbox[3] = std::max(f.bbox[3], p.latDeg);
        }
}

namespace {

std::string resolveMappingPath(const std::string& nameOrPath)
{
    if (nameOrPath.find('/') == std::string::npos && nameOrPath.find('.') == std::string::npos)
        return resourcePath("mappings/" + nameOrPath + ".json");
    return nameOrPath;
}

int materialId(const JsonField& field, const MaterialTable& materials)
{
    const std::string name = field.str();
    const int id = materials.find(name);
    if (id < 0) field.fail("unknown material '" + name + "' (not in " + materials.materialsPath() + ")");
    return id;
}

} // namespace

bool FeatureMapping::matches(const std::string& pattern, const std::string& value)
{
    if (pattern == "*") return !value.empty();
    std::stringstream ss(pattern);
    std::string alt;
    while (std::getline(ss, alt, '|')) {
        if (alt == value) return true;
        const auto dots = alt.find("..");
        if (dots != std::string::npos && !value.empty()) {
            char* end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (end == value.c_str()) continue;
            const double lo = std::atof(alt.substr(0, dots).c_str());
            const double hi = std::atof(alt.substr(dots + 2).c_str());
            if (v >= lo && v <= hi) return true;
        }
    }
    return false;
}

std::optional<double> FeatureMapping::parseHeightM(const std::string& text)
{
    const char* s = text.c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || !(v >= 0) || v > 2000) return std::nullopt;
    std::string unit(end);
    unit.erase(std::remove_if(unit.begin(), unit.end(), [](unsigned char c) { return std::isspace(c); }), unit.end());
    if (unit.empty() || unit == "m") return v;
    if (unit == "ft" || unit == "'" || unit == "feet") return v * 0.3048;
    return std::nullopt;
}

FeatureMapping FeatureMapping::load(const std::string& path, const MaterialTable& materials)
{
    FeatureMapping fm;
    fm.path_ = path;
    const Json doc = readJsonFile(path);
    const JsonField rules = JsonField(doc, path)["rules"];
    for (std::size_t i = 0; i < rules.size(); ++i) {
        const JsonField r = rules[i];
        Rule rule;
        const JsonField m = r["match"];
        if (!m.isObject() || m.raw().empty()) m.fail("must be a non-empty object of key: pattern");
        for (const std::string& k : m.keys()) rule.match.emplace_back(k, m[k].str());
        rule.out.code = r["code"].str();
        rule.out.material = materialId(r["material"], materials);
        rule.out.priority = r.intOr("priority", 0);
        rule.out.sarOnly = r.boolOr("sarOnly", false);
        rule.out.widthM = r.numOr("widthM", 0.0);
        rule.out.footprintM = r.numOr("footprintM", 10.0);
        if (rule.out.widthM < 0) r["widthM"].fail("must be >= 0");
        if (r.has("heightM")) {
            rule.out.heightM = r["heightM"].num();
            rule.out.heightSource = "fixed";
        }
        if (r.has("height")) {
            const JsonField h = r["height"];
            rule.hasHeightRule = true;
            rule.heightTag = h.strOr("heightTag", "");
            rule.levelsTag = h.strOr("levelsTag", "");
            rule.classTag = h.strOr("classTag", "");
            rule.metresPerLevel = h.numOr("metresPerLevel", 3.0);
            if (h.has("defaultM")) rule.defaultM = h["defaultM"].num();
            if (h.has("classDefaultsM")) {
                const JsonField cd = h["classDefaultsM"];
                for (const std::string& k : cd.keys()) rule.classDefaultsM[k] = cd[k].num(); // keys() refuses a non-object (fuzzing)
            }
        }
        fm.rules_.push_back(std::move(rule));
    }
    return fm;
}

FeatureMapping FeatureMapping::loadNamedOrFile(const std::string& nameOrPath, const MaterialTable& materials)
{
    return load(resolveMappingPath(nameOrPath), materials);
}

std::optional<MappedFeature> FeatureMapping::map(const AttributeLookup& attr) const
{
    for (const Rule& rule : rules_) {
        bool ok = true;
        for (const auto& [key, pattern] : rule.match)
            if (!matches(pattern, attr(key))) {
                ok = false;
                break;
            }
        if (!ok) continue;
        MappedFeature out = rule.out;
        if (rule.hasHeightRule) {
            // The stated rule: explicit height, else levels x metresPerLevel, else a per-class
            // default, else the rule's default.
            std::optional<double> h;
            if (!rule.heightTag.empty()) h = parseHeightM(attr(rule.heightTag));
            if (h) out.heightSource = "tag";
            if (!h && !rule.levelsTag.empty()) {
                const std::string lv = attr(rule.levelsTag);
                char* end = nullptr;
                const double levels = std::strtod(lv.c_str(), &end);
                if (end != lv.c_str() && levels > 0 && levels < 300) {
                    h = levels * rule.metresPerLevel;
                    out.heightSource = "levels";
                }
            }
            if (!h && !rule.classTag.empty()) {
                auto it = rule.classDefaultsM.find(attr(rule.classTag));
                if (it != rule.classDefaultsM.end()) {
                    h = it->second;
                    out.heightSource = "class default";
                }
            }
            if (!h && rule.defaultM) {
                h = rule.defaultM;
                out.heightSource = "default";
            }
            out.heightM = h.value_or(0.0);
        }
        if (out.heightSource.empty()) out.heightSource = "none";
        return out;
    }
    return std::nullopt;
}

LandCoverMapping LandCoverMapping::loadNamedOrFile(const std::string& nameOrPath, const MaterialTable& materials)
{
    LandCoverMapping lm;
    lm.path_ = resolveMappingPath(nameOrPath);
    const Json doc = readJsonFile(lm.path_);
    const JsonField classes = JsonField(doc, lm.path_)["classes"];
    for (std::size_t i = 0; i < classes.size(); ++i) {
        const JsonField c = classes[i];
        Class cls;
        cls.code = c["code"].str();
        cls.material = materialId(c["material"], materials);
        cls.heightM = c.numOr("heightM", 0.0);
        lm.classes_.emplace_back(c["codes"].str(), cls);
    }
    return lm;
}

const LandCoverMapping::Class* LandCoverMapping::find(int code) const
{
    const std::string v = std::to_string(code);
    for (const auto& [pattern, cls] : classes_)
        if (FeatureMapping::matches(pattern, v)) return &cls;
    return nullptr;
}

} // namespace sarsnap::core
