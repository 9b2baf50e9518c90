// sarsnap-cli snapshot ...: one SAR snapshot, end to end, written as PNG, GeoTIFF, JSON and
// (with --layers) every intermediate layer.
#include "Commands.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "CliArgs.h"
#include "CliRequest.h"
#include "base/AtomicFiles.h"
#include "output/SensorWriter.h"
#include "output/SnapshotWriter.h"
#include "sensors/SensorPipeline.h"
#include "sar/SnapshotPipeline.h"
#include "sar/SnapshotRequest.h"
#include "study/EffectPreset.h"

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp = "usage: sarsnap-cli snapshot (--scene MANIFEST|default | --dem RASTER [--features SOURCE]...)\n"
                    "    [--center LAT,LON] [--scale NMI] [--grid N]\n"
                    "    [--ownship LAT,LON,ALT_FT --heading DEG | --range NMI --bearing DEG --alt FT --heading DEG]\n"
                    "    [--mode NAME] [--seed N] [--fidelity report1989|fast|default|reference]\n"
                    "    [--flat-earth] [--params FILE.json] [--gain SLOPE,INTERCEPT] --out PREFIX [--layers] [--threads N]\n"
                    "    [--sensors sar,visual,ir] [--time ISO8601] [--env-preset day|night] [--air-temp C] [--air-swing K]\n"
                    "    [--humidity PCT] [--wind MS] [--cloud 0..1] [--band lwir|mwir]\n"
                    "    [--correlation high-density|correlated] [--polygons N]\n"
                    "Writes PREFIX.png (8-bit, gain applied), PREFIX.tif (GeoTIFF, local azimuthal equidistant CRS),\n"
                    "PREFIX.json (request, geometry, timings); with --layers also PREFIX_elevation/height/reflectivity/\n"
                    "shadow/incidence/prenoise.tif (float32). --sensors visual adds PREFIX_visual.png/.tif (RGB, the SAR's\n"
                    "georeference), ir adds PREFIX_ir.tif (float32 surface temperature K, band radiance W/(m2 sr)) and\n"
                    "PREFIX_ir.png (white-hot, automatic gain), both PREFIX_sensors.json (sun, timings); sar is the default.\n"
                    "--time 2026-06-21T14:00Z (UTC), +HH:MM (offset) or no zone (the patch's local mean solar time);\n"
                    "--env-preset day|night sets 14:00 or 02:00 local, clear sky; --air-temp is the daily mean.\n"
                    "--correlation correlated samples the terrain from the visual database's mesh of at most --polygons\n"
                    "triangles (default 4000, up to 1000000) and leaves out SAR-only features; high-density (the default)\n"
                    "uses the full DEM and every feature.\n"
                    "--preset NAME|FILE.json applies an effect preset ('defaults', 'report 1989' or a preset file) over\n"
                    "--params; PREFIX.json records its name and the effective parameters' hash.\n"
                    "--params reads a request JSON (the GUI's session file);\n"
                    "options on the command line override it; the scene's default patch and ownship fill what is omitted.\n";

} // namespace

int snapshotCommand(const std::vector<std::string>& argv)
{
    auto opts = sceneOptions();
    for (const auto& o : requestOptions()) opts.push_back(o);
    for (const char* o : {"mode", "seed", "fidelity", "params", "gain", "out", "threads", "save-request", "preset"}) opts.push_back(o);
    for (const char* o : {"sensors", "time", "env-preset", "air-temp", "air-swing", "humidity", "wind", "cloud", "band"}) opts.push_back(o);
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
        file = requestJsonOf(readJsonFile(fileName));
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
    SensorSet sensors = fromFile.sensors;
    if (auto v = args.value("sensors")) sensors = parseSensors(*v, "--sensors");
    std::vector<std::string> outputs = sensors.sar ? snapshotOutputPaths(*out, args.flag("layers")) : std::vector<std::string>{};
    for (const auto& p : sensorOutputPaths(*out, sensors)) outputs.push_back(p);
    if (auto sr = args.value("save-request")) outputs.push_back(*sr);
    const auto scene = loadSceneRefusingOutputs(args, ref, fileName, outputs);

    SnapshotRequest req;
    req.scene = ref;
    req.patch = sceneDefaults(scene.get());
    if (!fileName.empty()) {
        req = requestFromJson(file, fileName, req);
        req.scene = ref;
    }
    if (auto p = args.value("preset")) applyPreset(resolvePreset(*p), req); // over the file, under the options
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

    req.sensors = sensors;
    if (auto p = args.value("env-preset")) req.environment = environmentPreset(*p, req.environment, "--env-preset");
    if (auto t = args.value("time")) req.environment.time = *t;
    if (auto v = args.value("air-temp")) req.environment.airTempC = CliArgs::number("air-temp", *v);
    if (auto v = args.value("air-swing")) req.environment.airSwingK = CliArgs::number("air-swing", *v);
    if (auto v = args.value("humidity")) req.environment.humidityPct = CliArgs::number("humidity", *v);
    if (auto v = args.value("wind")) req.environment.windMs = CliArgs::number("wind", *v);
    if (auto v = args.value("cloud")) req.environment.cloud = CliArgs::number("cloud", *v);
    if (auto v = args.value("band")) req.environment.band = parseBand(*v, "--band");

    SnapshotPipeline pipeline(scene);
    const Snapshot snap = pipeline.run(req);
    const auto dir = std::filesystem::path(*out).parent_path();
    if (!dir.empty() && !std::filesystem::exists(dir)) throw InputError("--out " + *out + ": folder " + dir.string() + " does not exist");
    // Visual and IR on the snapshot's own geometry and plan view; every file in one set.
    std::optional<SensorViews> views;
    if (sensors.visual || sensors.ir) {
        SensorPipeline sp(scene);
        views = sp.run(snap.geometry, snap.planView, req.environment, sensors, req.params.shadow);
    }
    AtomicFiles set;
    if (sensors.sar) addSnapshotFiles(snap, *out, args.flag("layers"), set);
    if (views) addSensorFiles(*views, *out, set);
    const auto files = set.commit();
    if (auto sr = args.value("save-request")) writeRequestFile(req, *sr);

    std::printf("snapshot %dx%d of %s in %.1f ms (squint %.1f deg, blur %s, %.2f %% on fallback elevation)\n", snap.geometry->grid(),
                snap.geometry->grid(), scene->name().c_str(), snap.totalMs, snap.geometry->squintDeg(), blurName(snap.blur),
                100 * snap.planView->fallbackFraction);
    for (const auto& t : snap.timings)
        std::printf("  %-12s %8.2f ms%s%s%s\n", t.stage.c_str(), t.ms, t.skipped ? "  [skipped]" : "", t.note.empty() ? "" : "  ",
                    t.note.c_str());
    if (views) {
        std::printf("sensors %s at %s: sun azimuth %.2f, elevation %.2f deg; %.1f ms\n", sensorsText(sensors).c_str(),
                    formatIsoUtc(views->sun.time).c_str(), views->sun.position.azimuthDeg, views->sun.position.elevationDeg,
                    views->totalMs);
        for (const auto& t : views->timings)
            std::printf("  %-13s %8.2f ms%s%s\n", t.stage.c_str(), t.ms, t.note.empty() ? "" : "  ", t.note.c_str());
    }
    for (const auto& f : files) std::printf("wrote %s\n", f.c_str());
    return 0;
}

} // namespace sarsnap::cli
