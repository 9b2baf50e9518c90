#include "batch/JobGenerator.h"

#include "base/Error.h"
#include "base/Geo.h"
#include "base/Units.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace sarsnap::core {

namespace {

std::vector<double> numbers(const JsonField& g, const std::string& key, std::vector<double> dflt)
{
    if (!g.has(key)) {
        if (dflt.empty()) g.fail(key + ": missing (a list of numbers)");
        return dflt;
    }
    const JsonField list = g[key];
    if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < list.size(); ++i) v.push_back(list[i].num());
    return v;
}

std::vector<std::string> strings(const JsonField& g, const std::string& key, std::vector<std::string> dflt)
{
    if (!g.has(key)) return dflt;
    const JsonField list = g[key];
    if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of names");
    std::vector<std::string> v;
    for (std::size_t i = 0; i < list.size(); ++i) v.push_back(list[i].str());
    return v;
}

std::vector<LatLon> centres(const JsonField& g)
{
    if (g.has("centers") == g.has("area")) g.fail("give either \"centers\" (a list of [lat, lon]) or \"area\"");
    std::vector<LatLon> c;
    if (g.has("centers")) {
        const JsonField list = g["centers"];
        if (!list.isArray() || list.size() == 0) list.fail("must be a non-empty list of [lat, lon]");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const JsonField p = list[i];
            if (!p.isArray() || p.size() != 2) p.fail("must be [lat, lon] in degrees");
            c.push_back({p[0].num(), p[1].num()});
        }
        return c;
    }
    const JsonField a = g["area"];
    for (const auto& k : a.keys())
        if (k != "south" && k != "west" && k != "north" && k != "east" && k != "stepNmi")
            a.fail("unknown field '" + k + "'; known here: south, west, north, east, stepNmi");
    const double s = a["south"].num(), w = a["west"].num(), n = a["north"].num(), e = a["east"].num();
    const double step = a["stepNmi"].num();
    if (!(s >= -89 && n <= 89 && s <= n)) a.fail("south..north must be within -89..89 degrees with south <= north");
    if (!(w >= -180 && e <= 360 && w <= e)) a.fail("west..east must be within -180..360 degrees with west <= east");
    if (!(step >= 0.05 && step <= 600)) a["stepNmi"].fail("must be 0.05..600 nmi");
    // A nautical mile is a minute of latitude; across, a minute shrinks with cos(latitude).
    // Counts use a small tolerance so an edge landing exactly on the bound is kept on every platform.
    const double dLat = step / 60.0;
    const auto rows = static_cast<std::size_t>(std::floor((n - s) / dLat + 1e-9)) + 1;
    for (std::size_t i = 0; i < rows; ++i) {
        const double lat = s + static_cast<double>(i) * dLat;
        const double dLon = dLat / std::cos(lat * kPi / 180.0);
        const auto cols = static_cast<std::size_t>(std::floor((e - w) / dLon + 1e-9)) + 1;
        for (std::size_t j = 0; j < cols; ++j) c.push_back({lat, w + static_cast<double>(j) * dLon});
        if (c.size() > kMaxGeneratedJobs) a.fail("more than " + std::to_string(kMaxGeneratedJobs) + " centres: a larger stepNmi");
    }
    return c;
}

} // namespace

std::vector<BatchJob> generateJobs(const Json& spec, const std::string& file, const std::string& baseDir)
{
    const JsonField root(spec, file);
    for (const auto& k : root.keys())
        if (k != "generate" && k != "request" && k != "comment" && (k.empty() || k[0] != '_'))
            root.fail("unknown field '" + k + "'; known here: generate, request");
    const JsonField g = root["generate"];
    static const std::set<std::string> known = {"scene",       "centers",     "area",        "scalesNmi", "rangesNmi",
                                                "bearingsDeg", "altitudesFt", "headingsDeg", "modes",     "fidelities",
                                                "sensors",     "seeds",       "grid"};
    for (const auto& k : g.keys())
        if (!known.count(k) && k != "comment" && (k.empty() || k[0] != '_'))
            g.fail("unknown field '" + k +
                   "'; known here: scene, centers, area, scalesNmi, rangesNmi, bearingsDeg, "
                   "altitudesFt, headingsDeg, modes, fidelities, sensors, seeds, grid");
    if (!g.has("scene")) g.fail("scene: missing (\"default\", a manifest path, or {\"dem\": ..., \"features\": [...]})");
    const Json scene = g["scene"].raw();
    if (!scene.is_string() && !scene.is_object()) g["scene"].fail("must be a manifest path, \"default\" or {\"dem\": ...}");

    const auto cs = centres(g);
    const auto scales = numbers(g, "scalesNmi", {});
    const auto ranges = numbers(g, "rangesNmi", {});
    const auto bearings = numbers(g, "bearingsDeg", {});
    const auto alts = numbers(g, "altitudesFt", {});
    const bool headingGiven = g.has("headingsDeg");
    const auto headings = numbers(g, "headingsDeg", {0.0}); // placeholder: broadside per bearing
    const auto modes = strings(g, "modes", {"map"});
    const auto fidelities = strings(g, "fidelities", {"default"});
    const auto sensors = strings(g, "sensors", {"sar"});
    for (std::size_t i = 0; i < sensors.size(); ++i)
        if (sensors[i] != "sar") g["sensors"][i].fail("'" + sensors[i] + "' is not a sensor of this build; known: sar");
    std::vector<std::uint64_t> seeds;
    for (double s : numbers(g, "seeds", {1.0})) {
        if (s < 0 || s != std::floor(s) || s > 9.007199254740992e15) g["seeds"].fail("must be non-negative integers");
        seeds.push_back(static_cast<std::uint64_t>(s));
    }
    Json base = Json::object();
    if (root.has("request")) {
        base = root["request"].raw();
        if (!base.is_object()) root["request"].fail("must be an object (request fields every job shares)");
    }
    if (g.has("grid")) base["patch"]["grid"] = g["grid"].integer();

    long double total = 1;
    for (std::size_t n : {cs.size(), scales.size(), ranges.size(), bearings.size(), alts.size(), headings.size(), modes.size(),
                          fidelities.size(), sensors.size(), seeds.size()})
        total *= n;
    if (total > kMaxGeneratedJobs)
        g.fail("the product is " + std::to_string(static_cast<double>(total)) + " jobs, more than " + std::to_string(kMaxGeneratedJobs));

    std::vector<BatchJob> jobs;
    jobs.reserve(static_cast<std::size_t>(total));
    for (const LatLon& c : cs)
        for (double scale : scales)
            for (double range : ranges)
                for (double bearing : bearings)
                    for (double alt : alts)
                        for (double h : headings)
                            for (const auto& mode : modes)
                                for (const auto& fid : fidelities)
                                    for (const auto& sensor : sensors)
                                        for (std::uint64_t seed : seeds) {
                                            BatchJob job;
                                            job.index = jobs.size();
                                            char id[32];
                                            std::snprintf(id, sizeof id, "g%07zu", job.index);
                                            job.id = id;
                                            job.origin = file + ": job " + std::to_string(job.index) + " (" + job.id + ")";
                                            job.baseDir = baseDir;
                                            const double heading = headingGiven ? h : std::fmod(bearing + 90.0, 360.0);
                                            job.generated = GeneratedParams{c.latDeg, c.lonDeg, scale, range,  bearing, alt,
                                                                            heading,  mode,     fid,   sensor, seed};
                                            Json r = base;
                                            r["scene"] = scene;
                                            r["patch"]["lat"] = c.latDeg;
                                            r["patch"]["lon"] = c.lonDeg;
                                            r["patch"]["scaleNmi"] = scale;
                                            r["mode"] = mode;
                                            r["fidelity"] = fid;
                                            r["seed"] = seed;
                                            // The ownship's position needs the geodesic: the runner
                                            // places it from job.generated when it resolves the job.
                                            job.request = std::move(r);
                                            jobs.push_back(std::move(job));
                                        }
    return jobs;
}

} // namespace sarsnap::core
