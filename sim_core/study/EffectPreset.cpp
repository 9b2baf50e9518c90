#include "study/EffectPreset.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "sar/RequestValidation.h"

#include <cstdint>
#include <cstdio>
#include <fstream>

namespace sarsnap::core {

namespace {

const std::vector<EffectSection> kSections = {EffectSection::PlanView,    EffectSection::Shadow,   EffectSection::Incidence,
                                              EffectSection::Brightening, EffectSection::FarShore, EffectSection::Blur,
                                              EffectSection::Noise};

std::vector<EffectPreset> makeBuiltIns()
{
    EffectPreset defaults{"defaults", paramsFor(Fidelity::Default), true};
    EffectPreset report{"report 1989", paramsFor(Fidelity::Report1989), true};
    return {defaults, report};
}

std::string sectionList()
{
    std::string s;
    for (EffectSection e : kSections) s += (s.empty() ? "" : ", ") + std::string(sectionKey(e));
    return s;
}

/// Problems of one request's "params.*" fields only, retold as the preset file's.
std::vector<std::string> paramsProblems(const SnapshotParams& params, const std::string& file)
{
    // A request that is valid in everything but the parameters (the default scene's patch), so that
    // only the preset's own fields can fail; the intrapatch grid is checked against the largest grid.
    SnapshotRequest r;
    r.patch.center = {0.0, 0.0};
    r.patch.ownship.position = {-0.05, 0.0};
    r.patch.ownship.altFt = 10000;
    r.patch.grid = GeometryLimits{}.maxGrid;
    r.params = params;
    const std::string prefix = "request: params";
    std::vector<std::string> out;
    for (const std::string& p : requestProblems(r)) {
        // Supersampling against the grid is the request's to check (it depends on its grid).
        if (p.rfind("request: params.planView.supersample:", 0) == 0 && p.find(" at grid ") != std::string::npos) continue;
        if (p.rfind(prefix, 0) == 0) out.push_back(describe(file, "", p.substr(std::string("request: ").size())));
    }
    return out;
}

void copySection(SnapshotParams& to, const SnapshotParams& from, EffectSection s)
{
    switch (s) {
    case EffectSection::PlanView: to.planView = from.planView; break;
    case EffectSection::Shadow: to.shadow = from.shadow; break;
    case EffectSection::Incidence: to.incidence = from.incidence; break;
    case EffectSection::Brightening: to.brightening = from.brightening; break;
    case EffectSection::FarShore: to.farShore = from.farShore; break;
    case EffectSection::Blur: to.blur = from.blur; break;
    case EffectSection::Noise: to.noise = from.noise; break;
    }
}

void diffJson(const Json& a, const Json& b, const std::string& path, std::vector<ParamDifference>& out)
{
    if (a == b) return;
    if (a.is_object() && b.is_object()) {
        // Keys in the order of a (the canonical writer's), then any only in b.
        for (auto it = a.begin(); it != a.end(); ++it)
            diffJson(it.value(), b.contains(it.key()) ? b[it.key()] : Json(), path + "." + it.key(), out);
        for (auto it = b.begin(); it != b.end(); ++it)
            if (!a.contains(it.key())) diffJson(Json(), it.value(), path + "." + it.key(), out);
        return;
    }
    if (a.is_array() && b.is_array() && a.size() == b.size()) {
        for (std::size_t i = 0; i < a.size(); ++i) diffJson(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
        return;
    }
    out.push_back({path, a.dump(), b.dump()});
}

} // namespace

const std::vector<EffectSection>& effectSections() { return kSections; }

const char* sectionKey(EffectSection s)
{
    switch (s) {
    case EffectSection::PlanView: return "planView";
    case EffectSection::Shadow: return "shadow";
    case EffectSection::Incidence: return "incidence";
    case EffectSection::Brightening: return "brightening";
    case EffectSection::FarShore: return "farShore";
    case EffectSection::Blur: return "blur";
    case EffectSection::Noise: return "noise";
    }
    return "";
}

EffectSection parseSection(const std::string& key)
{
    for (EffectSection s : kSections)
        if (key == sectionKey(s)) return s;
    throw InputError("unknown effect section '" + key + "' (known: " + sectionList() + ")");
}

const std::vector<EffectPreset>& builtInPresets()
{
    static const std::vector<EffectPreset> presets = makeBuiltIns();
    return presets;
}

bool isBuiltInPreset(const std::string& name)
{
    for (const EffectPreset& p : builtInPresets())
        if (p.name == name) return true;
    return false;
}

const EffectPreset& builtInPreset(const std::string& name)
{
    std::string names;
    for (const EffectPreset& p : builtInPresets()) {
        if (p.name == name) return p;
        names += (names.empty() ? "'" : ", '") + p.name + "'";
    }
    throw InputError("no built-in preset named '" + name + "' (built-in: " + names + ")");
}

Json effectParamsJson(const SnapshotParams& p)
{
    Json all = paramsToJson(p);
    Json j = Json::object();
    for (EffectSection s : kSections) j[sectionKey(s)] = all[sectionKey(s)];
    return j;
}

Json presetToJson(const EffectPreset& p) { return {{"preset", p.name}, {"params", effectParamsJson(p.params)}}; }

std::vector<std::string> presetProblems(const SnapshotParams& params, const std::string& file) { return paramsProblems(params, file); }

EffectPreset presetFromJson(const Json& j, const std::string& file)
{
    const JsonField root(j, file);
    if (!root.isObject()) root.fail("a preset must be a JSON object {\"preset\": NAME, \"params\": {...}}");
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& k = it.key();
        if (k == "preset" || k == "params" || k == "comment" || (!k.empty() && k[0] == '_')) continue;
        throw InputError(describe(file, k, "unknown field; a preset holds \"preset\" (its name) and \"params\" (" + sectionList() + ")"));
    }
    EffectPreset p;
    p.name = root.has("preset") ? root["preset"].str() : std::string();
    if (p.name.empty()) root.fail("needs a \"preset\" name");
    if (isBuiltInPreset(p.name)) root["preset"].fail("'" + p.name + "' is a built-in preset's name; a preset file needs its own name");
    p.params = builtInPreset("defaults").params;
    if (root.has("params")) {
        const JsonField params = root["params"];
        if (!params.isObject()) params.fail("must be an object of effect sections (" + sectionList() + ")");
        for (auto it = j["params"].begin(); it != j["params"].end(); ++it) {
            const std::string& k = it.key();
            if (k == "comment" || (!k.empty() && k[0] == '_')) continue;
            try {
                parseSection(k);
            } catch (const InputError&) {
                throw InputError(describe(file, "params." + k,
                                          k == "gain" ? "the display gain is not part of a preset (it never re-simulates)"
                                                      : "not an effect section (known: " + sectionList() + ")"));
            }
        }
        // The request reader maps the fields (types, unknown keys named with suggestions).
        SnapshotRequest r;
        r.params = p.params;
        r = requestFromJson(Json{{"params", j["params"]}}, file, r);
        p.params = r.params;
    }
    const std::vector<std::string> problems = paramsProblems(p.params, file);
    if (!problems.empty()) {
        std::string all;
        for (const std::string& s : problems) all += (all.empty() ? "" : "\n") + s;
        throw InputError(all);
    }
    return p;
}

EffectPreset loadPreset(const std::string& path) { return presetFromJson(readJsonFile(path), path); }

EffectPreset resolvePreset(const std::string& nameOrPath)
{
    if (isBuiltInPreset(nameOrPath)) return builtInPreset(nameOrPath);
    return loadPreset(nameOrPath);
}

void savePreset(const EffectPreset& p, const std::string& path)
{
    if (p.builtIn || isBuiltInPreset(p.name))
        throw InputError(describe(path, "preset", "'" + p.name + "' is a built-in preset and read-only; save it under another name"));
    if (p.name.empty()) throw InputError(describe(path, "preset", "a preset needs a name"));
    const std::vector<std::string> problems = paramsProblems(p.params, path);
    if (!problems.empty()) {
        std::string all;
        for (const std::string& s : problems) all += (all.empty() ? "" : "\n") + s;
        throw InputError(all);
    }
    AtomicFiles file; // replaced whole or not at all
    {
        std::ofstream out(file.add(path));
        out << presetToJson(p).dump(2) << "\n";
        out.flush();
        if (!out) throw InputError(describe(path, "", "cannot write the preset (does the folder exist? is the disk full?)"));
    }
    file.commit();
}

EffectPreset presetFromRequest(const SnapshotRequest& r, const std::string& name) { return {name, r.params, false}; }

void applyPreset(const EffectPreset& p, SnapshotRequest& r)
{
    for (EffectSection s : kSections) copySection(r.params, p.params, s);
    r.preset = p.name;
}

std::string presetBaseName(const std::string& name)
{
    const std::string suffix = kPresetEditedSuffix;
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        return name.substr(0, name.size() - suffix.size());
    return name;
}

std::string recordedPresetName(const EffectPreset& p, const SnapshotParams& params)
{
    return parameterDifferences(p.params, params).empty() ? p.name : p.name + kPresetEditedSuffix;
}

void resetSection(SnapshotParams& params, EffectSection s, const SnapshotParams& from) { copySection(params, from, s); }

void resetAll(SnapshotParams& params, const SnapshotParams& from)
{
    for (EffectSection s : kSections) copySection(params, from, s);
}

std::vector<ParamDifference> parameterDifferences(const SnapshotParams& a, const SnapshotParams& b)
{
    std::vector<ParamDifference> out;
    const Json ja = paramsToJson(a), jb = paramsToJson(b);
    // Request order of the sections (not the sorted keys of the JSON object).
    for (EffectSection s : kSections) diffJson(ja[sectionKey(s)], jb[sectionKey(s)], std::string("params.") + sectionKey(s), out);
    return out;
}

SnapshotParams resolveNoise(const SnapshotParams& p, const RadarMode& mode)
{
    SnapshotParams q = p;
    const NoiseInUse n = noiseInUse(p.noise.sigma, p.noise.threshold, mode);
    q.noise.sigma = n.sigma;
    q.noise.threshold = n.threshold;
    return q;
}

std::string fnv1a64Hex(const std::string& bytes)
{
    std::uint64_t h = 14695981039346656037ULL; // the FNV-1a 64 offset basis
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string effectiveParamsHash(const SnapshotParams& p) { return fnv1a64Hex(effectParamsJson(p).dump()); }

std::string snapshotParamsHash(const Snapshot& s)
{
    SnapshotParams q = s.request.params;
    q.noise.sigma = s.sigma;
    q.noise.threshold = s.noiseThreshold;
    return effectiveParamsHash(q);
}

} // namespace sarsnap::core
