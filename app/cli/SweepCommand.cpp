// sarsnap-cli sweep ...: a parameter sweep (the experimenter's research runs): every combination of the
// --vary fields' values on one base request and seed, through one pipeline (sim_core/study/Sweep.h).
#include "Commands.h"

#include "CliArgs.h"
#include "CliRequest.h"
#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "sar/SnapshotRequest.h"
#include "study/EffectPreset.h"
#include "study/Sweep.h"

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp = "usage: sarsnap-cli sweep --params BASE.json --vary FIELD=V1,V2,... [--vary FIELD2=...] --out DIR\n"
                    "    [--preset NAME|FILE.json] [--no-cache] [--thumb PX] [--threads N]\n"
                    "Runs BASE.json (a request: the GUI's session file) and then every combination of the varied values on\n"
                    "the same request and seed. FIELD is a request JSON path: farShore.pixels, blur.noneAboveDeg,\n"
                    "noise.sigma, incidence.tlu (a [list]), shadow.rays, mode, seed, ... (a params section may be named\n"
                    "without 'params.'). Every combination is validated before any run. Writes into DIR (created):\n"
                    "base.png and run_NNN.png (gain applied, as `snapshot` writes them), contact_sheet.png (labelled\n"
                    "thumbnails), sweep.csv (one row per run: the varied values, per-stage and total ms, cached stages,\n"
                    "mean, std, shadow and saturated fractions, RMSE / max / changed fraction against the base, the\n"
                    "parameters' hash) and sweep_request.json. Runs are ordered so the latest stage's field varies\n"
                    "fastest and earlier stages are reused from the cache; --no-cache runs each from scratch.\n"
                    "--preset applies an effect preset ('defaults', 'report 1989' or a preset file) to the base first.\n";

} // namespace

int sweepCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"params", "vary", "out", "preset", "thumb", "threads"}, {"help", "no-cache"});
    if (args.flag("help")) {
        std::cout << kHelp;
        return 0;
    }
    if (!args.positional().empty()) throw InputError("unexpected argument '" + args.positional()[0] + "'");
    const auto paramsFile = args.value("params");
    if (!paramsFile) throw InputError("--params BASE.json is required (a request file, e.g. the GUI's session)");
    const auto out = args.value("out");
    if (!out) throw InputError("--out DIR is required");
    if (std::filesystem::exists(*out) && !std::filesystem::is_directory(*out))
        throw InputError("--out " + *out + ": exists and is not a folder");
    if (auto t = args.value("threads")) {
        const double n = CliArgs::number("threads", *t);
        if (n < 1 || n > 256 || n != std::floor(n)) throw InputError("option --threads: must be 1..256, got " + *t);
        cv::setNumThreads(static_cast<int>(n));
    }
    SweepOptions options;
    options.reuseStages = !args.flag("no-cache");
    if (auto t = args.value("thumb")) {
        const double n = CliArgs::number("thumb", *t);
        if (n < 32 || n > 1024 || n != std::floor(n)) throw InputError("option --thumb: must be 32..1024 pixels, got " + *t);
        options.thumbnailPx = static_cast<int>(n);
    }
    std::vector<SweepAxis> axes;
    for (const std::string& v : args.values("vary")) axes.push_back(parseSweepAxis(v));
    if (axes.empty()) throw InputError("at least one --vary FIELD=V1,V2,... is required");
    std::size_t runs = 1;
    for (const SweepAxis& a : axes) runs *= a.values.size();

    const Json file = requestJsonOf(readJsonFile(*paramsFile));
    SnapshotRequest fromFile = requestFromJson(file, *paramsFile);
    SceneRef ref = fromFile.scene;
    const auto& m = ref.manifest;
    if (!m.empty() && m != "default" && std::filesystem::path(m).is_relative())
        ref.manifest = (std::filesystem::path(*paramsFile).parent_path() / m).string();
    if (ref.manifest.empty() && ref.dem.empty()) throw InputError(describe(*paramsFile, "scene", "the base request names no scene"));
    // Outputs never overwrite inputs: before any work, and again once the scene named its files.
    const std::vector<std::string> outputs = runs <= 1000 ? sweepOutputPaths(*out, runs) : std::vector<std::string>{};
    const auto scene = loadSceneRefusingOutputs(args, ref, *paramsFile, outputs);

    SnapshotRequest base;
    base.scene = ref;
    base.patch = sceneDefaults(scene.get());
    base = requestFromJson(file, *paramsFile, base);
    base.scene = ref;
    if (auto p = args.value("preset")) applyPreset(resolvePreset(*p), base);

    const SweepResult res = runSweep(scene, base, axes, *out, options);
    std::printf("sweep of %zu runs (+ base) on %s, %dx%d, seed %llu: %.1f ms%s\n", res.runs.size(), scene->name().c_str(), base.patch.grid,
                base.patch.grid, static_cast<unsigned long long>(base.seed), res.totalMs,
                options.reuseStages ? "" : " (every run from scratch)");
    auto line = [&](const SweepRun& r) {
        std::string values, cached;
        for (std::size_t a = 0; a < axes.size(); ++a) values += (a ? " " : "") + axes[a].field + "=" + r.values[a];
        for (const StageTiming& t : r.timings)
            if (t.cached && t.stage != "brightening" && t.stage != "farShore") cached += (cached.empty() ? "" : ",") + t.stage;
        std::printf("  %-8s %-40s %9.1f ms  cached: %-40s rmse %7.3f, changed %6.2f %%\n", r.name.c_str(), values.c_str(), r.totalMs,
                    cached.empty() ? "-" : cached.c_str(), r.vsBase.rmse, 100 * r.vsBase.changedFraction);
    };
    line(res.base);
    for (const SweepRun& r : res.runs) line(r);
    std::printf("wrote %zu files into %s (sweep.csv, contact_sheet.png)\n", res.files.size(), out->c_str());
    return 0;
}

} // namespace sarsnap::cli
