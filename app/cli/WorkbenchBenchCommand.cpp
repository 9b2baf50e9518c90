// sarsnap-cli bench-workbench: what one edit in each of the experimenter's workbench panels
// costs (issue 12: "the bench reports the re-run time of each panel's stage"). On the default
// scene's default request at the given grid, the pipeline is warmed once; then for each panel its
// parameter is edited and un-edited, run after run, on the same SnapshotPipeline the GUI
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
    std::function<void(SnapshotRequest&)> edit; ///< one edit of the base request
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
        {"far shore", "params.farShore.pixels", [](SnapshotRequest& r) { r.params.farShore.pixels += 1; }},
        {"brightening", "params.brightening.stepM", [](SnapshotRequest& r) { r.params.brightening.stepM += 1; }},
        {"incidence (TLU)", "params.incidence.tlu", [](SnapshotRequest& r) { r.params.incidence.tlu[16] *= 0.8; }},
        {"incidence (k1)", "params.incidence.k1", [](SnapshotRequest& r) { r.params.incidence.k1 += 0.05; }},
        {"blur (kernel)", "params.blur.smallKernel+largeKernel",
         [](SnapshotRequest& r) {
             // Both kernels, so the one in use at this squint is edited whichever it is.
             r.params.blur.smallKernel[0] *= 1.2;
             r.params.blur.largeKernel[0] *= 1.2;
             r.params.blur.noneAboveDeg = 90; // so that a kernel applies even broadside
         }},
        {"noise", "params.noise.sigma", [](SnapshotRequest& r) { r.params.noise.sigma = 11.0; }},
        {"shadow smoothing", "params.shadow.smoothKernel", [](SnapshotRequest& r) { r.params.shadow.smoothKernel[0] *= 1.5; }},
        {"fidelity (rays)", "params.shadow.rays", [](SnapshotRequest& r) { r.params.shadow.rays = r.params.shadow.rays == 0 ? 9 : r.params.shadow.rays + 1; }},
        {"gain", "params.gain.intercept", [](SnapshotRequest& r) { r.params.gain.intercept = 10.0; }},
    };
    std::printf("bench-workbench: default scene, grid %d x %d, %d runs per panel, %d threads; full snapshot %.1f ms\n", grid, grid,
                runs, cv::getNumThreads(), first.totalMs);
    std::printf("| panel | field | median ms | min ms | max ms | stages re-run |\n|---|---|---:|---:|---:|---|\n");
    for (const PanelEdit& e : edits) {
        std::vector<double> ms;
        std::set<std::string> ran;
        SnapshotRequest edited = base;
        e.edit(edited);
        // Alternately the edit and the base (blur's edit also sets noneAboveDeg, so its base is
        // the same with the kernels as they were): each run differs from the last in one edit.
        SnapshotRequest undone = base;
        if (std::string(e.panel) == "blur (kernel)") undone.params.blur.noneAboveDeg = 90;
        pipe.run(undone); // untimed: the start of this panel's runs
        for (int k = 0; k < runs; ++k) {
            const Snapshot s = pipe.run(k % 2 == 0 ? edited : undone);
            ms.push_back(s.totalMs);
            for (const StageTiming& t : s.timings)
                if (!t.cached && t.stage != "brightening" && t.stage != "farShore") ran.insert(t.stage);
        }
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
