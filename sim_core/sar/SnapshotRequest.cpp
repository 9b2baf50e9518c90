#include "sar/SnapshotRequest.h"

#include "sar/RequestFields.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>

namespace sarsnap::core {

RadarMode modeOf(const RadarModeTable& table, const SnapshotRequest& r)
{
    return r.radarModes.empty() ? table.mode(r.mode) : table.withValues(r.radarModes).mode(r.mode);
}

Json paramsToJson(const SnapshotParams& p)
{
    SnapshotRequest r;
    r.params = p;
    return requestToJson(r)["params"];
}

Json requestToJson(const SnapshotRequest& r)
{
    Json j = Json::object();
    for (const RequestField& f : requestFields()) {
        Json v = f.toJson(r);
        if (f.optional && v.is_null()) continue; // only when set: requests without it keep their JSON
        j[f.pointer()] = std::move(v);
    }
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
                if (const std::size_t d = editDistance(k, c.key()); d < bestD) {
                    bestD = d;
                    best = c.key();
                }
            std::string known;
            for (auto c = schema.begin(); c != schema.end(); ++c) known += (known.empty() ? "" : ", ") + c.key();
            throw InputError(describe(
                file, field, "unknown field" + (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; known here: " + known));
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
    for (const RequestField& f : requestFields()) {
        // The field's cursor when every object on its path is present (absent fields keep `r`'s).
        std::optional<JsonField> at(root);
        std::size_t from = 0;
        while (at) {
            const std::size_t dot = f.path.find('.', from);
            const std::string key = f.path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
            if (!at->has(key)) at.reset();
            else at.emplace((*at)[key]);
            if (dot == std::string::npos) break;
            from = dot + 1;
        }
        if (at) f.fromJson(*at, r);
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
