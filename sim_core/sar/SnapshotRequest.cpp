#include "sar/SnapshotRequest.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace sarsnap::core {

namespace {

/// Lists every parameter once, for both directions of the JSON mapping.
template <class V>
void visitParams(V& v, SnapshotParams& p)
{
    v.group("planView");
    v.field("supersample", p.planView.supersample);
    v.field("texture", p.planView.texture);
    v.field("smoothNormals", p.planView.smoothNormals);
    v.group("shadow");
    v.field("rays", p.shadow.rays);
    v.field("intrapatchGrid", p.shadow.intrapatchGrid);
    v.field("curvature", p.shadow.curvature);
    v.field("kFactor", p.shadow.kFactor);
    v.field("reportDistance", p.shadow.reportDistance);
    v.field("sweep", p.shadow.sweep);
    v.field("raySamplesPerPost", p.shadow.raySamplesPerPost);
    v.field("smoothRows", p.shadow.smoothRows);
    v.field("smoothCols", p.shadow.smoothCols);
    v.field("smoothKernel", p.shadow.smoothKernel);
    v.group("incidence");
    v.field("k1", p.incidence.k1);
    v.field("k2", p.incidence.k2);
    v.field("tlu", p.incidence.tlu);
    v.field("collimated", p.incidence.collimated);
    v.group("brightening");
    v.field("enabled", p.brightening.enabled);
    v.field("stepM", p.brightening.stepM);
    v.field("pixels", p.brightening.pixels);
    v.field("shift", p.brightening.shift);
    v.group("farShore");
    v.field("enabled", p.farShore.enabled);
    v.field("waterSource", p.farShore.waterSource);
    v.field("waterThreshold", p.farShore.waterThreshold);
    v.field("pixels", p.farShore.pixels);
    v.field("shift", p.farShore.shift);
    v.group("blur");
    v.field("narrowBelowDeg", p.blur.narrowBelowDeg);
    v.field("noneAboveDeg", p.blur.noneAboveDeg);
    v.field("largeRows", p.blur.largeRows);
    v.field("largeCols", p.blur.largeCols);
    v.field("largeKernel", p.blur.largeKernel);
    v.field("smallRows", p.blur.smallRows);
    v.field("smallCols", p.blur.smallCols);
    v.field("smallKernel", p.blur.smallKernel);
    v.group("noise");
    v.field("sigma", p.noise.sigma);
    v.field("threshold", p.noise.threshold);
    v.group("gain");
    v.field("slope", p.gain.slope);
    v.field("intercept", p.gain.intercept);
}

struct Writer {
    Json& root;
    std::string g;
    void group(const char* name) { g = name; root[g] = Json::object(); }
    template <class T> void field(const char* name, const T& value) { root[g][name] = value; }
    void field(const char* name, const SweepKind& s)
    {
        root[g][name] = s == SweepKind::Radial ? "radial" : s == SweepKind::Wavefront ? "wavefront" : "parallel";
    }
    void field(const char* name, const WaterSource& s) { root[g][name] = waterSourceName(s); }
};

struct Reader {
    const JsonField& root;
    std::string g;
    bool has = false;
    void group(const char* name)
    {
        g = name;
        has = root.has(g);
    }
    bool present(const char* name) const { return has && root[g].has(name); }
    void field(const char* name, int& v) { if (present(name)) v = root[g][name].integer(); }
    void field(const char* name, double& v) { if (present(name)) v = root[g][name].num(); }
    void field(const char* name, bool& v) { if (present(name)) v = root[g][name].boolean(); }
    void field(const char* name, std::vector<double>& v)
    {
        if (!present(name)) return;
        const JsonField f = root[g][name];
        v.clear();
        for (std::size_t i = 0; i < f.size(); ++i) {
            // JSON has no NaN: a null or string here is refused by num() with the field named.
            v.push_back(f[i].num());
        }
    }
    void field(const char* name, SweepKind& v)
    {
        if (!present(name)) return;
        const std::string s = root[g][name].str();
        if (s == "parallel") v = SweepKind::Parallel;
        else if (s == "radial") v = SweepKind::Radial;
        else if (s == "wavefront") v = SweepKind::Wavefront;
        else root[g][name].fail("must be 'parallel', 'radial' or 'wavefront', got '" + s + "'");
    }
    void field(const char* name, WaterSource& v)
    {
        if (!present(name)) return;
        const std::string s = root[g][name].str();
        if (!parseWaterSource(s, v)) root[g][name].fail("must be 'either', 'flag' or 'reflectivity', got '" + s + "'");
    }
};

} // namespace

RadarMode modeOf(const RadarModeTable& table, const SnapshotRequest& r)
{
    return r.radarModes.empty() ? table.mode(r.mode) : table.withValues(r.radarModes).mode(r.mode);
}

Json paramsToJson(const SnapshotParams& p)
{
    Json j = Json::object();
    Writer w{j, ""};
    visitParams(w, const_cast<SnapshotParams&>(p));
    return j;
}

Json requestToJson(const SnapshotRequest& r)
{
    Json scene;
    if (!r.scene.dem.empty()) scene = {{"dem", r.scene.dem}, {"features", r.scene.features}};
    else scene = r.scene.manifest;
    Json j = {
        {"scene", scene},
        {"patch", {{"lat", r.patch.center.latDeg}, {"lon", r.patch.center.lonDeg}, {"scaleNmi", r.patch.scaleNmi}, {"grid", r.patch.grid}}},
        {"ownship", {{"lat", r.patch.ownship.position.latDeg}, {"lon", r.patch.ownship.position.lonDeg},
                     {"altFt", r.patch.ownship.altFt}, {"headingDeg", r.patch.ownship.headingDeg}}},
        {"mode", r.mode},
        {"seed", r.seed},
        {"fidelity", fidelityName(r.fidelity)},
        {"maxRangeNmi", r.limits.maxRangeNmi},
        {"params", paramsToJson(r.params)},
        {"sensors", sensorsText(r.sensors)},
        {"environment", {{"time", r.environment.time}, {"airTempC", r.environment.airTempC}, {"airSwingK", r.environment.airSwingK},
                         {"humidityPct", r.environment.humidityPct}, {"windMs", r.environment.windMs}, {"cloud", r.environment.cloud},
                         {"band", bandName(r.environment.band)}}},
        {"correlation", correlationName(r.correlation)},
        {"polygons", r.polygons},
    };
    if (!r.radarModes.empty()) {
        Json m = Json::object();
        for (const auto& [name, v] : r.radarModes) m[name] = {{"sigma", v.sigma}, {"threshold", v.threshold}};
        j["radarModes"] = m;
    }
    // Only when set, like the preset: requests without overrides keep the JSON they had.
    if (!r.environment.thermal.empty()) {
        Json t = Json::object();
        for (const auto& [name, m] : r.environment.thermal) t[name] = thermalMaterialJson(m);
        j["environment"]["thermal"] = t;
    }
    // Only when set: requests without a preset keep the JSON (and the hashes of it) they had.
    if (!r.preset.empty()) j["preset"] = r.preset;
    return j;
}

const char* correlationName(Correlation c) { return c == Correlation::Correlated ? "correlated" : "high-density"; }

Correlation parseCorrelation(const std::string& name)
{
    if (name == "high-density") return Correlation::HighDensity;
    if (name == "correlated") return Correlation::Correlated;
    throw InputError("correlation must be 'high-density' or 'correlated', got '" + name + "'");
}

namespace {

/// Edits from `a` to `b`, ignoring case: insertions, deletions, substitutions, and a swap of
/// two neighbouring letters as one edit (optimal string alignment), so "sede" is one edit from
/// "seed" and two from "mode".
std::size_t editDistance(const std::string& a, const std::string& b)
{
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    auto same = [&](std::size_t i, std::size_t j) { return std::tolower(a[i]) == std::tolower(b[j]); };
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same(i - 1, j - 1) ? 0 : 1)});
            if (i > 1 && j > 1 && same(i - 1, j - 2) && same(i - 2, j - 1)) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

/// A misspelt field must not be ignored silently (the request would run with the default):
/// every key of `given` must exist in `schema` (what requestToJson writes), recursively;
/// "comment" and keys starting with "_" are the user's notes.
void refuseUnknownKeys(const Json& given, const Json& schema, const std::string& file, const std::string& path)
{
    if (!given.is_object() || !schema.is_object()) return;
    for (auto it = given.begin(); it != given.end(); ++it) {
        const std::string& k = it.key();
        if (k == "comment" || (!k.empty() && k[0] == '_')) continue;
        const std::string field = path.empty() ? k : path + "." + k;
        const auto s = schema.find(k);
        if (s != schema.end() && s->is_object() && s->empty()) continue; // a free-form map, checked by its parser
        if (s == schema.end()) {
            std::string best;
            std::size_t bestD = 3; // suggest only close names
            for (auto c = schema.begin(); c != schema.end(); ++c)
                if (const std::size_t d = editDistance(k, c.key()); d < bestD) { bestD = d; best = c.key(); }
            std::string known;
            for (auto c = schema.begin(); c != schema.end(); ++c) known += (known.empty() ? "" : ", ") + c.key();
            throw InputError(describe(file, field, "unknown field" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                                                       "; known here: " + known));
        }
        refuseUnknownKeys(*it, *s, file, field);
    }
}

/// Every field a request may hold (the scene as a DEM with features: its object form).
const Json& requestSchema()
{
    static const Json schema = [] {
        SnapshotRequest r;
        r.scene.dem = "dem";
        r.preset = "preset";
        Json j = requestToJson(r);
        j["environment"]["thermal"] = Json::object(); // a map by material: parseThermalMaterial checks its keys
        j["radarModes"] = Json::object();             // a map by mode: requestFromJson checks its keys
        return j;
    }();
    return schema;
}

} // namespace

SnapshotRequest requestFromJson(const Json& j, const std::string& file, SnapshotRequest r)
{
    const JsonField root(j, file);
    if (!root.isObject()) root.fail("a request must be a JSON object");
    refuseUnknownKeys(j, requestSchema(), file, "");
    if (root.has("scene")) {
        const JsonField s = root["scene"];
        r.scene = {};
        if (s.isString()) {
            r.scene.manifest = s.str();
        } else {
            r.scene.dem = s["dem"].str();
            if (s.has("features"))
                for (std::size_t i = 0; i < s["features"].size(); ++i) r.scene.features.push_back(s["features"][i].str());
        }
    }
    if (root.has("patch")) {
        const JsonField p = root["patch"];
        r.patch.center.latDeg = p.numOr("lat", r.patch.center.latDeg);
        r.patch.center.lonDeg = p.numOr("lon", r.patch.center.lonDeg);
        r.patch.scaleNmi = p.numOr("scaleNmi", r.patch.scaleNmi);
        r.patch.grid = p.intOr("grid", r.patch.grid);
    }
    if (root.has("ownship")) {
        const JsonField o = root["ownship"];
        r.patch.ownship.position.latDeg = o.numOr("lat", r.patch.ownship.position.latDeg);
        r.patch.ownship.position.lonDeg = o.numOr("lon", r.patch.ownship.position.lonDeg);
        r.patch.ownship.altFt = o.numOr("altFt", r.patch.ownship.altFt);
        r.patch.ownship.headingDeg = o.numOr("headingDeg", r.patch.ownship.headingDeg);
    }
    r.mode = root.strOr("mode", r.mode);
    if (root.has("seed")) {
        const double s = root["seed"].num();
        if (s < 0 || s != std::floor(s) || s > 9.007199254740992e15) root["seed"].fail("must be a non-negative integer");
        r.seed = static_cast<std::uint64_t>(s);
    }
    if (root.has("fidelity")) {
        try {
            r.fidelity = parseFidelity(root["fidelity"].str());
        } catch (const InputError& e) {
            root["fidelity"].fail(e.what());
        }
        applyFidelity(r.fidelity, r.params);
    }
    r.limits.maxRangeNmi = root.numOr("maxRangeNmi", r.limits.maxRangeNmi);
    if (root.has("sensors")) {
        const std::string list = root["sensors"].str();
        try {
            r.sensors = parseSensors(list, "sensors");
        } catch (const InputError&) {
            root["sensors"].fail("'" + list + "' must be a comma-separated list of sar, visual, ir (at least one)");
        }
    }
    if (root.has("environment")) {
        const JsonField e = root["environment"];
        Environment& env = r.environment;
        env.time = e.strOr("time", env.time);
        env.airTempC = e.numOr("airTempC", env.airTempC);
        env.airSwingK = e.numOr("airSwingK", env.airSwingK);
        env.humidityPct = e.numOr("humidityPct", env.humidityPct);
        env.windMs = e.numOr("windMs", env.windMs);
        env.cloud = e.numOr("cloud", env.cloud);
        if (e.has("band")) {
            const std::string b = e["band"].str();
            if (b != "lwir" && b != "mwir") e["band"].fail("'" + b + "' must be 'lwir' (8-12 um) or 'mwir' (3-5 um)");
            env.band = parseBand(b, "environment.band");
        }
        if (e.has("thermal")) {
            const JsonField t = e["thermal"];
            env.thermal.clear();
            for (const std::string& name : t.keys()) env.thermal[name] = parseThermalMaterial(t[name], name);
        }
    }
    if (root.has("correlation")) {
        const std::string c = root["correlation"].str();
        if (c == "high-density") r.correlation = Correlation::HighDensity;
        else if (c == "correlated") r.correlation = Correlation::Correlated;
        else root["correlation"].fail("must be 'high-density' or 'correlated', got '" + c + "'");
    }
    r.polygons = root.intOr("polygons", r.polygons); // its range is checked by validateRequest
    r.preset = root.strOr("preset", r.preset); // its length is checked by validateRequest
    if (root.has("radarModes")) {
        const JsonField modes = root["radarModes"];
        r.radarModes.clear();
        for (const std::string& name : modes.keys()) {
            const JsonField m = modes[name];
            for (const std::string& k : m.keys())
                if (k != "sigma" && k != "threshold" && k != "comment") m[k].fail("unknown field; known here: sigma, threshold");
            RadarModeValues v;
            v.sigma = m["sigma"].num();
            v.threshold = m.numOr("threshold", -1.0);
            r.radarModes[name] = v; // ranges and mode names: validateRequest
        }
    }
    if (root.has("params")) {
        const JsonField params = root["params"];
        Reader rd{params, ""};
        visitParams(rd, r.params);
    }
    return r;
}

SnapshotRequest readRequestFile(const std::string& path, SnapshotRequest base)
{
    return requestFromJson(requestJsonOf(readJsonFile(path)), path, std::move(base));
}

Json requestJsonOf(Json j)
{
    // A summary holds the request under "request" beside the geometry ("radar"); a request has
    // neither key.
    if (j.is_object() && j.contains("request") && j.contains("radar") && j["request"].is_object()) return j["request"];
    return j;
}

void writeRequestFile(const SnapshotRequest& r, const std::string& path)
{
    AtomicFiles file; // a session file is replaced whole or not at all
    {
        std::ofstream out(file.add(path));
        out << requestToJson(r).dump(2) << "\n";
        out.flush();
        if (!out) throw InputError(describe(path, "", "cannot write the request file (does the folder exist? is the disk full?)"));
    }
    file.commit();
}

} // namespace sarsnap::core
