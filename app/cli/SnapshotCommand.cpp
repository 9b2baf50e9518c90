// sarsnap-cli snapshot ...: one SAR snapshot, end to end, written as PNG, GeoTIFF, JSON and
// (with --layers) every intermediate layer.
#include "Commands.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "CliArgs.h"
#include "CliRequest.h"
#include "base/AtomicFiles.h"
#include "output/SnapshotWriter.h"
#include "sar/SnapshotPipeline.h"
#include "sar/SnapshotRequest.h"

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp =
    "usage: sarsnap-cli snapshot (--scene MANIFEST|default | --dem RASTER [--features SOURCE]...)\n"
    "    [--center LAT,LON] [--scale NMI] [--grid N]\n"
    "    [--ownship LAT,LON,ALT_FT --heading DEG | --range NMI --bearing DEG --alt FT --heading DEG]\n"
    "    [--mode NAME] [--seed N] [--fidelity report1989|fast|default|reference]\n"
    "    [--flat-earth] [--params FILE.json] [--gain SLOPE,INTERCEPT] --out PREFIX [--layers] [--threads N]\n"
    "    [--correlation high-density|correlated] [--polygons N]\n"
    "Writes PREFIX.png (8-bit, gain applied), PREFIX.tif (GeoTIFF, local azimuthal equidistant CRS),\n"
    "PREFIX.json (request, geometry, timings); with --layers also PREFIX_elevation/height/reflectivity/\n"
    "shadow/incidence/prenoise.tif (float32). --params reads a request JSON (the GUI's session file);\n"
    "options on the command line override it; the scene's default patch and ownship fill what is omitted.\n"
    "--correlation correlated samples the terrain from the visual database's mesh of at most --polygons\n"
    "triangles (default 4000, up to 1000000) and leaves out SAR-only features; high-density (the default)\n"
    "uses the full DEM and every feature.\n";

} // namespace

int snapshotCommand(const std::vector<std::string>& argv)
{
    auto opts = sceneOptions();
    for (const auto& o : requestOptions()) opts.push_back(o);
    for (const char* o : {"mode", "seed", "fidelity", "params", "gain", "out", "threads", "save-request"}) opts.push_back(o);
    for (const auto& o : correlationOptions()) opts.push_back(o);
    const CliArgs args(argv, opts, {"help", "flat-earth", "layers"});
    if (args.flag("help")) {
        std::cout << kHelp << kSceneHelp << kRequestHelp;
        return 0;
    }
    if (!args.positional().empty()) throw InputError("unexpected argument '" + args.positional()[0] + "'");
    const auto out = args.value("out");
    if (!out) throw InputError("--out PREFIX is required");
    if (auto t = args.value("threads")) {
        const double n = CliArgs::number("threads", *t);
        if (n < 1 || n > 256 || n != std::floor(n)) throw InputError("option --threads: must be 1..256, got " + *t);
        cv::setNumThreads(static_cast<int>(n));
    }

    // Layers: the request file, then the scene's defaults under it, then the options over both.
    Json file;
    std::string fileName;
    SnapshotRequest fromFile;
    if (auto p = args.value("params")) {
        fileName = *p;
        file = readJsonFile(fileName);
        fromFile = requestFromJson(file, fileName);
        // A manifest named relative to the request file.
        const auto& m = fromFile.scene.manifest;
        if (!m.empty() && m != "default" && std::filesystem::path(m).is_relative())
            fromFile.scene.manifest = (std::filesystem::path(fileName).parent_path() / m).string();
    }
    SceneRef ref = fromFile.scene;
    if (auto s = args.value("scene")) ref = {*s, "", {}};
    if (auto d = args.value("dem")) ref = {"", *d, args.values("features")};
    if (ref.manifest.empty() && ref.dem.empty())
        throw InputError("no scene: give --scene MANIFEST|default, --dem RASTER, or a --params file naming one");
    // Outputs never overwrite inputs: checked before any work, and again once the scene named
    // its own files.
    std::vector<std::string> outputs = snapshotOutputPaths(*out, args.flag("layers"));
    if (auto sr = args.value("save-request")) outputs.push_back(*sr);
    std::vector<std::string> inputs = {fileName, ref.manifest, ref.dem};
    inputs.insert(inputs.end(), ref.features.begin(), ref.features.end());
    refuseOutputsThatAreInputs(outputs, inputs);
    const auto scene = Scene::load(ref);
    for (const auto& d : scene->dems()) inputs.push_back(d->path());
    for (const auto& r : scene->featureReports()) inputs.push_back(r.path);
    refuseOutputsThatAreInputs(outputs, inputs);

    SnapshotRequest req;
    req.scene = ref;
    req.patch = sceneDefaults(scene.get());
    if (!fileName.empty()) {
        req = requestFromJson(file, fileName, req);
        req.scene = ref;
    }
    applyRequestOptions(args, req.patch, true);
    if (auto m = args.value("mode")) req.mode = *m;
    if (auto s = args.value("seed")) {
        const double v = CliArgs::number("seed", *s);
        if (v < 0 || v != std::floor(v)) throw InputError("option --seed: must be a non-negative integer, got " + *s);
        req.seed = static_cast<std::uint64_t>(v);
    }
    if (auto f = args.value("fidelity")) {
        req.fidelity = parseFidelity(*f);
        applyFidelity(req.fidelity, req.params);
    }
    if (args.flag("flat-earth")) req.params.shadow.curvature = false;
    applyCorrelationOptions(args, req);
    if (auto g = args.value("gain")) {
        const auto v = CliArgs::numbers("gain", *g, 2);
        req.params.gain = {v[0], v[1]};
    }

    SnapshotPipeline pipeline(scene);
    const Snapshot snap = pipeline.run(req);
    const auto dir = std::filesystem::path(*out).parent_path();
    if (!dir.empty() && !std::filesystem::exists(dir)) throw InputError("--out " + *out + ": folder " + dir.string() + " does not exist");
    const auto files = writeSnapshot(snap, *out, args.flag("layers"));
    if (auto sr = args.value("save-request")) writeRequestFile(req, *sr);

    std::printf("snapshot %dx%d of %s in %.1f ms (squint %.1f deg, blur %s, %.2f %% on fallback elevation)\n",
                snap.geometry->grid(), snap.geometry->grid(), scene->name().c_str(), snap.totalMs,
                snap.geometry->squintDeg(), blurName(snap.blur), 100 * snap.planView->fallbackFraction);
    for (const auto& t : snap.timings)
        std::printf("  %-12s %8.2f ms%s%s%s\n", t.stage.c_str(), t.ms, t.skipped ? "  [skipped]" : "",
                    t.note.empty() ? "" : "  ", t.note.c_str());
    for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
    return 0;
}

} // namespace sarsnap::cli
