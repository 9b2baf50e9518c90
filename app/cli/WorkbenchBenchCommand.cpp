// sarsnap-cli bench-workbench: what one edit in each of the experimenter's workbench panels
// costs (issue 12: "the bench reports the re-run time of each panel's stage"). On the default
// scene's default request at the given grid, the pipeline is warmed once; then for each panel its
// parameter is toggled between two values, run after run, on the same SnapshotPipeline the GUI
// uses, so only the stages after the edit re-run (the stage cache). Prints the median, minimum
// and maximum of the whole re-run and the stages that ran. Timings are printed, never asserted.
#include "Commands.h"

#include "CliArgs.h"
#include "CliRequest.h"
#include "base/Error.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <set>

namespace sarsnap::cli {

using namespace core;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct PanelEdit {
    const char* panel;
    const char* field;
    std::function<void(SnapshotRequest&, bool)> set; ///< the two values: false, true
};

} // namespace

int workbenchBenchCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"grid", "runs", "threads"}, {"help"});
    if (args.flag("help")) {
        std::cout << "usage: sarsnap-cli bench-workbench [--grid N (1024)] [--runs N (7)] [--threads N]\n"
                     "Re-run time of one edit in each workbench panel (default scene, default request).\n";
        return 0;
    }
    const int grid = args.value("grid") ? static_cast<int>(CliArgs::number("grid", *args.value("grid"))) : 1024;
    const int runs = args.value("runs") ? static_cast<int>(CliArgs::number("runs", *args.value("runs"))) : 7;
    if (runs < 1 || runs > 100) throw InputError("option --runs: must be 1..100");
    if (auto t = args.value("threads")) cv::setNumThreads(static_cast<int>(CliArgs::number("threads", *t)));
    const auto scene = Scene::loadManifest(defaultSceneManifest());
    SnapshotRequest base;
    base.scene.manifest = "default";
    base.patch = sceneDefaults(scene.get());
    base.patch.grid = grid;
    SnapshotPipeline pipe(scene);
    const Snapshot first = pipe.run(base);

    const std::vector<PanelEdit> edits = {
        {"far shore", "params.farShore.pixels", [](SnapshotRequest& r, bool b) { r.params.farShore.pixels = b ? 4 : 3; }},
        {"brightening", "params.brightening.stepM", [](SnapshotRequest& r, bool b) { r.params.brightening.stepM = b ? 3.0 : 2.0; }},
        {"incidence (TLU)", "params.incidence.tlu", [](SnapshotRequest& r, bool b) { r.params.incidence.tlu[16] = b ? 0.5 : 0.7071067811865476; }},
        {"incidence (k1)", "params.incidence.k1", [](SnapshotRequest& r, bool b) { r.params.incidence.k1 = b ? 0.35 : 0.3; }},
        {"blur (kernel)", "params.blur.smallKernel+largeKernel",
         [](SnapshotRequest& r, bool b) {
             // Both kernels, so the one in use at this squint is edited whichever it is.
             r.params.blur.smallKernel[0] = b ? 0.3 : 0.25;
             r.params.blur.largeKernel[0] = b ? 0.04 : 1.0 / 32;
         }},
        {"noise", "params.noise.sigma", [](SnapshotRequest& r, bool b) { r.params.noise.sigma = b ? 11.0 : 10.0; }},
        {"shadow smoothing", "params.shadow.smoothKernel", [](SnapshotRequest& r, bool b) { r.params.shadow.smoothKernel[4] = b ? 0.2 : 1.0 / 9; }},
        {"fidelity (rays)", "params.shadow.rays", [](SnapshotRequest& r, bool b) { r.params.shadow.rays = b ? 10 : 9; }},
        {"gain", "params.gain.intercept", [](SnapshotRequest& r, bool b) { r.params.gain.intercept = b ? 10.0 : 0.0; }},
    };
    std::printf("bench-workbench: default scene, grid %d x %d, %d runs per panel, %d threads; full snapshot %.1f ms\n", grid, grid,
                runs, cv::getNumThreads(), first.totalMs);
    std::printf("| panel | field | median ms | min ms | max ms | stages re-run |\n|---|---|---:|---:|---:|---|\n");
    for (const PanelEdit& e : edits) {
        std::vector<double> ms;
        std::set<std::string> ran;
        SnapshotRequest r = base;
        for (int k = 0; k < runs; ++k) {
            e.set(r, k % 2 == 0);
            const Snapshot s = pipe.run(r);
            ms.push_back(s.totalMs);
            for (const StageTiming& t : s.timings)
                if (!t.cached && t.stage != "brightening" && t.stage != "farShore") ran.insert(t.stage);
        }
        e.set(r, false);
        pipe.run(r); // back to the base for the next panel
        std::string stages;
        // In pipeline order.
        for (const char* st : {"geometry", "planView", "shadows", "incidence", "blur", "noise"})
            if (ran.count(st)) stages += (stages.empty() ? "" : ", ") + std::string(st);
        std::printf("| %s | %s | %.1f | %.1f | %.1f | %s |\n", e.panel, e.field, median(ms), *std::min_element(ms.begin(), ms.end()),
                    *std::max_element(ms.begin(), ms.end()), stages.empty() ? "none" : stages.c_str());
    }
    return 0;
}

} // namespace sarsnap::cli
