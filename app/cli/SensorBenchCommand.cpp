// sarsnap-cli bench-sensors: the visual and IR plan views' speed: the thermal tables'
// build time, then per time of day the sun's shadows, the visual view and the IR view, on the
// default request's SAR plan view at the given grid. Timings are printed, never asserted.
#include "Commands.h"

#include "CliArgs.h"
#include "CliRequest.h"
#include "base/Error.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"
#include "sensors/SensorPipeline.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace sarsnap::cli {

using namespace core;

int sensorBenchCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"grid", "runs", "threads"}, {"help"});
    if (args.flag("help")) {
        std::cout << "usage: sarsnap-cli bench-sensors [--grid N (1024)] [--runs N (5)] [--threads N]\n"
                     "Times the visual and IR plan views on the default scene's default request.\n";
        return 0;
    }
    const int grid = args.value("grid") ? static_cast<int>(CliArgs::number("grid", *args.value("grid"))) : 1024;
    const int runs = args.value("runs") ? static_cast<int>(CliArgs::number("runs", *args.value("runs"))) : 5;
    if (runs < 1 || runs > 100) throw InputError("option --runs: must be 1..100");
    if (auto t = args.value("threads")) cv::setNumThreads(static_cast<int>(CliArgs::number("threads", *t)));
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest req;
    req.scene.manifest = "default";
    req.patch = sceneDefaults(scene.get());
    req.patch.grid = grid;
    SnapshotPipeline pipe(scene);
    const Snapshot snap = pipe.run(req);
    SensorPipeline sp(scene);
    const SensorSet all{false, true, true};
    auto stageMs = [](const SensorViews& v, const char* name) {
        for (const auto& t : v.timings)
            if (t.stage == name) return t.ms;
        return 0.0;
    };
    Environment env;
    env.time = "2026-06-21T06:00";
    const SensorViews first = sp.run(snap.geometry, snap.planView, env, all, req.params.shadow);
    std::printf("bench-sensors: default scene, grid %d x %d, %d runs per time, %d threads\n", grid, grid, runs, cv::getNumThreads());
    std::printf("thermal tables: %d columns x 720 steps (3 days spin-up + 1) built in %.1f ms; surface classes %.1f ms\n",
                first.tableColumns, stageMs(first, "thermalTables"), stageMs(first, "sensorSurface"));
    std::printf("%-6s %10s %10s %10s %14s\n", "time", "sun ms", "visual ms", "ir ms", "visual+ir ms");
    for (const char* hhmm : {"06:00", "09:00", "12:00", "15:00", "18:00", "21:00"}) {
        std::vector<double> sun, vis, ir;
        for (int k = 0; k < runs; ++k) {
            // A new time each run (a minute apart) so the sun's shadows are recomputed too.
            env.time = std::string("2026-06-21T") + hhmm + ":" + (k < 10 ? "0" : "") + std::to_string(k);
            const SensorViews v = sp.run(snap.geometry, snap.planView, env, all, req.params.shadow);
            sun.push_back(stageMs(v, "sunShadows"));
            vis.push_back(stageMs(v, "visual"));
            ir.push_back(stageMs(v, "ir"));
        }
        auto median = [](std::vector<double> x) {
            std::sort(x.begin(), x.end());
            return x[x.size() / 2];
        };
        std::vector<double> both(vis.size());
        for (std::size_t i = 0; i < vis.size(); ++i) both[i] = vis[i] + ir[i];
        std::printf("%-6s %10.2f %10.2f %10.2f %14.2f\n", hhmm, median(sun), median(vis), median(ir), median(both));
    }
    return 0;
}

} // namespace sarsnap::cli
