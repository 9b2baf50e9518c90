#include "CliRequest.h"

#include "base/Error.h"
#include "base/Units.h"
#include "base/AtomicFiles.h"
#include "scene/DefaultScene.h"
#include "study/EffectPreset.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sarsnap::cli {

using namespace core;

std::vector<std::string> sceneOptions() { return {"scene", "dem", "features"}; }
std::vector<std::string> requestOptions() { return {"center", "scale", "grid", "ownship", "heading", "range", "bearing", "alt"}; }

const char* const kSceneHelp =
    "  --scene MANIFEST|default   scene manifest JSON, or the embedded default scene\n"
    "  --dem RASTER               a bare DEM (DTED, SRTM .hgt[.zip], GeoTIFF, VRT) instead of a manifest\n"
    "  --features SOURCE          feature source for --dem (repeatable; GeoPackage, Shapefile, GeoJSON, OSM, SQLite)\n";
const char* const kRequestHelp =
    "  --center LAT,LON           patch centre, degrees (default: the scene's default patch)\n"
    "  --scale NMI                patch side: 0.65, 1.3 or 2.6 nmi (others accepted)\n"
    "  --grid N                   pixels per side, 64..4096 (default: the scene's default patch; 512 for default)\n"
    "  --ownship LAT,LON,ALT_FT   ownship position and altitude in feet MSL, with --heading\n"
    "  --range NMI --bearing DEG --alt FT\n"
    "                             ownship placed by ground range and true bearing from the ownship to the centre\n"
    "  --heading DEG              ownship true heading\n";

std::shared_ptr<Scene> loadScene(const CliArgs& args, bool required)
{
    const auto scene = args.value("scene");
    const auto dem = args.value("dem");
    if (scene && dem) throw InputError("give --scene or --dem, not both");
    if (!args.values("features").empty() && !dem) throw InputError("--features needs --dem (a manifest lists its own features)");
    if (scene) return Scene::loadManifest(*scene == "default" ? defaultSceneManifest() : *scene);
    if (dem) return Scene::fromFiles(*dem, args.values("features"));
    if (required) throw InputError("no scene: give --scene MANIFEST|default or --dem RASTER");
    return nullptr;
}

PatchRequest sceneDefaults(const Scene* scene)
{
    PatchRequest r;
    if (scene) {
        const SceneDefaults& d = scene->defaults();
        r.center = d.patchCenter;
        r.scaleNmi = d.scaleNmi;
        r.grid = d.grid;
        r.ownship = d.ownship;
    }
    return r;
}

void applyRequestOptions(const CliArgs& args, PatchRequest& r, bool complete)
{
    if (auto c = args.value("center")) {
        const auto v = CliArgs::numbers("center", *c, 2);
        r.center = {v[0], v[1]};
    } else if (!complete) {
        throw InputError("--center LAT,LON is required without a scene");
    }
    if (auto s = args.value("scale")) r.scaleNmi = CliArgs::number("scale", *s);
    if (auto g = args.value("grid")) {
        const double v = CliArgs::number("grid", *g);
        if (v != std::floor(v)) throw InputError("option --grid: '" + *g + "' is not an integer");
        r.grid = static_cast<int>(std::clamp(v, -1e9, 1e9));
    }
    const bool byPosition = args.value("ownship").has_value();
    const bool byRange = args.value("range") || args.value("bearing") || args.value("alt");
    if (byPosition && byRange) throw InputError("give --ownship LAT,LON,ALT_FT or --range/--bearing/--alt, not both");
    if (auto h = args.value("heading")) r.ownship.headingDeg = CliArgs::number("heading", *h);
    if (byPosition) {
        const auto v = CliArgs::numbers("ownship", *args.value("ownship"), 3);
        r.ownship.position = {v[0], v[1]};
        r.ownship.altFt = v[2];
    } else if (byRange) {
        if (!args.value("range") || !args.value("bearing") || !args.value("alt"))
            throw InputError("--range, --bearing and --alt go together");
        const double rangeNmi = CliArgs::number("range", *args.value("range"));
        if (rangeNmi < 0) throw InputError("option --range: must be >= 0 nmi, got " + *args.value("range"));
        const double bearing = CliArgs::number("bearing", *args.value("bearing"));
        r.ownship.position = pointAtRangeBearingTo(r.center, nmiToM(rangeNmi), bearing);
        r.ownship.altFt = CliArgs::number("alt", *args.value("alt"));
    } else if (!complete) {
        throw InputError("the ownship is required without a scene: --ownship LAT,LON,ALT_FT or --range/--bearing/--alt");
    }
}

std::vector<std::string> correlationOptions() { return {"correlation", "polygons"}; }

void applyCorrelationOptions(const CliArgs& args, SnapshotRequest& r)
{
    if (auto c = args.value("correlation")) {
        try {
            r.correlation = parseCorrelation(*c);
        } catch (const InputError& e) {
            throw InputError(std::string("option --correlation: ") + e.what());
        }
    }
    if (auto p = args.value("polygons")) {
        const double v = CliArgs::number("polygons", *p);
        if (v != std::floor(v)) throw InputError("option --polygons: '" + *p + "' is not an integer");
        r.polygons = static_cast<int>(std::clamp(v, -1e9, 1e9)); // the range is validateRequest's
    }
}

std::shared_ptr<Scene> loadSceneRefusingOutputs(const CliArgs& args, const SceneRef& ref, const std::string& requestFile,
                                                const std::vector<std::string>& outputs)
{
    std::vector<std::string> inputs = {requestFile, ref.manifest, ref.dem};
    inputs.insert(inputs.end(), ref.features.begin(), ref.features.end());
    if (auto p = args.value("preset"); p && !isBuiltInPreset(*p)) inputs.push_back(*p);
    refuseOutputsThatAreInputs(outputs, inputs);
    auto scene = Scene::load(ref);
    for (const auto& d : scene->dems()) inputs.push_back(d->path());
    for (const auto& r : scene->featureReports()) inputs.push_back(r.path);
    refuseOutputsThatAreInputs(outputs, inputs);
    return scene;
}

} // namespace sarsnap::cli
