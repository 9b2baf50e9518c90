#include "exercise/Exercise.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "patch/PatchGeometry.h"
#include "sar/RequestValidation.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace sarsnap::core {

namespace {

std::string num(double v)
{
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

/// A scene named by the request must exist: "default", or a file (manifest, DEM, features).
void checkScene(const SceneRef& s, const std::string& file, const std::string& field)
{
    auto exists = [](const std::string& p) {
        if (p.rfind("/vsizip/", 0) == 0) {
            const auto z = p.find(".zip");
            return z != std::string::npos && std::filesystem::exists(p.substr(8, z + 4 - 8));
        }
        return std::filesystem::exists(p);
    };
    if (s.manifest.empty() && s.dem.empty())
        throw InputError(describe(file, field + ".scene", "no scene: give \"default\", a manifest, or a DEM"));
    if (!s.manifest.empty() && s.manifest != "default" && !exists(s.manifest))
        throw InputError(describe(file, field + ".scene", "unknown scene '" + s.manifest + "' (not \"default\" and no such file)"));
    if (!s.dem.empty() && !exists(s.dem))
        throw InputError(describe(file, field + ".scene.dem", "unknown scene: no DEM file '" + s.dem + "'"));
    for (const auto& f : s.features)
        if (!exists(f)) throw InputError(describe(file, field + ".scene.features", "no feature file '" + f + "'"));
}

/// An inner refusal's message without its own leading "FILE: " (the outer one names the file).
std::string inner(const InputError& e, const std::string& file)
{
    std::string m = e.what();
    if (m.rfind(file + ": ", 0) == 0) m = m.substr(file.size() + 2);
    return m;
}

std::string relativeTo(const std::string& file, const std::string& p)
{
    if (p.empty() || p == "default" || p.rfind("/vsi", 0) == 0 || std::filesystem::path(p).is_absolute()) return p;
    return (std::filesystem::path(file).parent_path() / p).string();
}

} // namespace

bool targetInPatch(const SnapshotRequest& r, LatLon p, double* row, double* col)
{
    const PatchGeometry g(r.patch, r.limits);
    double rr = 0, cc = 0;
    g.latLonToPixel(p, rr, cc);
    if (row) *row = rr;
    if (col) *col = cc;
    return rr >= 0 && cc >= 0 && rr <= g.grid() && cc <= g.grid();
}

std::string requestHash(const SnapshotRequest& r)
{
    const std::string s = requestToJson(r).dump();
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string slug(const std::string& name)
{
    std::string s;
    for (unsigned char c : name) {
        if (std::isalnum(c)) s += static_cast<char>(std::tolower(c));
        else if (!s.empty() && s.back() != '_') s += '_';
    }
    while (!s.empty() && s.back() == '_') s.pop_back();
    return s.empty() ? "trial" : s.substr(0, 60);
}

Exercise exerciseFromJson(const Json& j, const std::string& file)
{
    const JsonField root(j, file);
    if (!root.isObject()) root.fail("an exercise file must be a JSON object with \"exercise\" and \"trials\"");
    for (const auto& k : root.keys())
        if (k != "exercise" && k != "trials" && k != "comment")
            throw InputError(describe(file, k, "unknown field (known: exercise, trials, comment)"));
    Exercise e;
    e.name = root["exercise"].str();
    if (e.name.empty()) throw InputError(describe(file, "exercise", "the exercise needs a name"));
    const JsonField trials = root["trials"];
    if (!trials.isArray() || trials.size() == 0) throw InputError(describe(file, "trials", "must be a non-empty array of trials"));
    std::set<std::string> names;
    for (std::size_t i = 0; i < trials.size(); ++i) {
        const JsonField t = trials[i];
        const std::string at = "trials[" + std::to_string(i) + "]";
        if (!t.isObject()) throw InputError(describe(file, at, "must be an object"));
        for (const auto& k : t.keys())
            if (k != "name" && k != "request" && k != "targets" && k != "correlation" && k != "comment")
                throw InputError(describe(file, at + "." + k, "unknown field (known: name, request, targets, correlation, comment)"));
        ExerciseTrial trial;
        if (!t.has("name")) throw InputError(describe(file, at + ".name", "missing: every trial needs a name"));
        trial.name = t["name"].str();
        if (trial.name.empty() || !names.insert(trial.name).second)
            throw InputError(describe(file, at + ".name", "'" + trial.name + "' must be non-empty and unique in the exercise"));
        const std::string named = at + " (" + trial.name + ")";
        if (!t.has("request")) throw InputError(describe(file, named + ".request", "missing: the snapshot request of the trial"));
        try {
            trial.request = requestFromJson(t["request"].raw(), file);
        } catch (const InputError& err) {
            throw InputError(describe(file, named + ".request", inner(err, file)));
        }
        trial.request.scene.manifest = relativeTo(file, trial.request.scene.manifest);
        trial.request.scene.dem = relativeTo(file, trial.request.scene.dem);
        for (auto& f : trial.request.scene.features) f = relativeTo(file, f);
        checkScene(trial.request.scene, file, named + ".request");
        try {
            validateRequest(trial.request);
        } catch (const InputError& err) {
            throw InputError(describe(file, named + ".request", inner(err, file)));
        }
        if (t.has("correlation") && !t["correlation"].raw().is_null()) {
            if (!t["correlation"].isString())
                throw InputError(describe(file, named + ".correlation", "reserved for the correlation mode: null or a string"));
            trial.correlation = t["correlation"].str();
        }
        if (!t.has("targets") || !t["targets"].isArray() || t["targets"].size() == 0)
            throw InputError(describe(file, named + ".targets", "missing target: every trial needs at least one {name, lat, lon}"));
        const JsonField targets = t["targets"];
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const JsonField g = targets[k];
            const std::string tat = named + ".targets[" + std::to_string(k) + "]";
            if (!g.isObject() || !g.has("name") || !g.has("lat") || !g.has("lon"))
                throw InputError(describe(file, tat, "missing target field: each target needs name, lat and lon"));
            for (const auto& key : g.keys())
                if (key != "name" && key != "lat" && key != "lon" && key != "comment")
                    throw InputError(describe(file, tat + "." + key, "unknown field (known: name, lat, lon, comment)"));
            ExerciseTarget target{g["name"].str(), {g["lat"].num(), g["lon"].num()}};
            if (target.name.empty()) throw InputError(describe(file, tat + ".name", "the target needs a name (the trainee's prompt)"));
            if (!std::isfinite(target.position.latDeg) || std::abs(target.position.latDeg) > 90 || !std::isfinite(target.position.lonDeg))
                throw InputError(describe(file, tat, "lat must be -90..90 and lon finite"));
            double row = 0, col = 0;
            if (!targetInPatch(trial.request, target.position, &row, &col))
                throw InputError(describe(file, tat + " (" + target.name + ")",
                                          num(target.position.latDeg) + ", " + num(target.position.lonDeg) +
                                              " lies outside the patch (pixel row " + num(std::round(row)) + ", column " +
                                              num(std::round(col)) + " of a " + std::to_string(trial.request.patch.grid) + " grid)"));
            trial.targets.push_back(target);
        }
        e.trials.push_back(std::move(trial));
    }
    return e;
}

Exercise readExerciseFile(const std::string& path) { return exerciseFromJson(readJsonFile(path), path); }

Json exerciseToJson(const Exercise& e)
{
    Json trials = Json::array();
    for (const auto& t : e.trials) {
        Json targets = Json::array();
        for (const auto& g : t.targets) targets.push_back({{"name", g.name}, {"lat", g.position.latDeg}, {"lon", g.position.lonDeg}});
        trials.push_back({{"name", t.name},
                          {"request", requestToJson(t.request)},
                          {"targets", targets},
                          {"correlation", t.correlation.empty() ? Json(nullptr) : Json(t.correlation)}});
    }
    return {{"exercise", e.name}, {"trials", trials}};
}

void writeExerciseFile(const Exercise& e, const std::string& path)
{
    AtomicFiles files;
    const std::string temp = files.add(path);
    {
        std::ofstream out(temp, std::ios::binary);
        out << exerciseToJson(e).dump(2) << "\n";
        out.close();
        if (!out) throw InputError(describe(path, "", "cannot write the exercise file"));
    }
    files.commit();
}

} // namespace sarsnap::core
