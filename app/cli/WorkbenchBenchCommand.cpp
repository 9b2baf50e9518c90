// sarsnap-cli bench-workbench: what one edit in each of the experimenter's workbench panels
// costs, so the workbench's promise of a live re-run can be measured per panel. On the default
// scene's default request at the given grid, the pipeline is warmed once; then for each panel its
// parameter is edited and un-edited, run after run, on the same SnapshotPipeline the GUI
// uses, so only the stages after the edit re-run (the stage cache). Prints the median, minimum
// and maximum of the whole re-run, the stages that ran with each one's median, the rest of the
// re-run (validation, cache keys, the depression range), and each median as a ratio to a fixed
// reference workload timed in the same process between the runs (a 3 x 3 cv::filter2D of a
// 1024 x 1024 float layer on one thread), so figures from a loaded machine can be compared.
// --profile FILE: perf record on this process while each panel's edits run again, the samples
// attributed to the stage running (app/cli/BenchProfile.h). Timings are printed, never asserted.
#include "Commands.h"

#include "BenchProfile.h"
#include "CliArgs.h"
#include "CliRequest.h"
#include "base/Error.h"
#include "sar/SnapshotPipeline.h"
#include "scene/DefaultScene.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>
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

/// The reference workload: one-thread 3 x 3 filter of a 1024 x 1024 float layer (ms).
double referenceMs()
{
    static const cv::Mat src = [] {
        cv::Mat m(1024, 1024, CV_32F);
        cv::randu(m, 0, 255);
        return m;
    }();
    cv::Mat dst;
    const int threads = cv::getNumThreads();
    cv::setNumThreads(1);
    const auto t0 = std::chrono::steady_clock::now();
    cv::filter2D(src, dst, CV_32F, cv::Mat::ones(3, 3, CV_32F) / 9.0f, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    cv::setNumThreads(threads);
    return ms;
}

struct PanelEdit {
    const char* panel;
    const char* field;
    std::function<void(SnapshotRequest&)> edit; ///< one edit of the base request
};

} // namespace

int workbenchBenchCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"grid", "runs", "threads", "profile"}, {"help"});
    if (args.flag("help")) {
        std::cout << "usage: sarsnap-cli bench-workbench [--grid N (1024)] [--runs N (7)] [--threads N] [--profile FILE.md]\n"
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
        {"blur (large kernel)", "params.blur.largeKernel",
         [](SnapshotRequest& r) {
             r.params.blur.largeKernel[0] *= 1.2;
             r.params.blur.narrowBelowDeg = r.params.blur.noneAboveDeg = 90; // the large kernel (4 x 8 by default) at any squint
         }},
        {"noise", "params.noise.sigma", [](SnapshotRequest& r) { r.params.noise.sigma = 11.0; }},
        {"shadow smoothing", "params.shadow.smoothKernel", [](SnapshotRequest& r) { r.params.shadow.smoothKernel[0] *= 1.5; }},
        {"fidelity (rays)", "params.shadow.rays",
         [](SnapshotRequest& r) { r.params.shadow.rays = r.params.shadow.rays == 0 ? 9 : r.params.shadow.rays + 1; }},
        {"gain", "params.gain.intercept", [](SnapshotRequest& r) { r.params.gain.intercept = 10.0; }},
    };
    std::vector<double> refs;
    for (int k = 0; k < 5; ++k) refs.push_back(referenceMs());
    std::printf("bench-workbench: default scene, grid %d x %d, %d runs per panel, %d threads; full snapshot %.1f ms\n", grid, grid, runs,
                cv::getNumThreads(), first.totalMs);
    std::printf("| panel | field | median ms | min ms | max ms | stages re-run: median ms | rest ms | median / ref |\n"
                "|---|---|---:|---:|---:|---|---:|---:|\n");
    for (const PanelEdit& e : edits) {
        std::vector<double> ms, rest;
        std::map<std::string, std::vector<double>> byStage;
        SnapshotRequest edited = base;
        e.edit(edited);
        // Alternately the edit and the base (blur's edit also sets noneAboveDeg, so its base is
        // the same with the kernels as they were): each run differs from the last in one edit.
        SnapshotRequest undone = base;
        if (std::string(e.panel) == "blur (kernel)") undone.params.blur.noneAboveDeg = 90;
        if (std::string(e.panel) == "blur (large kernel)") undone.params.blur.narrowBelowDeg = undone.params.blur.noneAboveDeg = 90;
        pipe.run(undone); // untimed: the start of this panel's runs
        for (int k = 0; k < runs; ++k) {
            const Snapshot s = pipe.run(k % 2 == 0 ? edited : undone);
            ms.push_back(s.totalMs);
            double staged = 0;
            for (const StageTiming& t : s.timings)
                if (!t.cached && t.stage != "brightening" && t.stage != "farShore" && t.stage != "intrapatchSweep") {
                    byStage[t.stage].push_back(t.ms);
                    staged += t.ms;
                }
            rest.push_back(s.totalMs - staged);
            refs.push_back(referenceMs());
        }
        std::string stages;
        // In pipeline order.
        for (const char* st : {"geometry", "terrainMesh", "planView", "shadows", "incidence", "blur", "noise"}) {
            auto it = byStage.find(st);
            if (it == byStage.end() || it->second.size() < ms.size()) continue; // ran in every run of this panel
            char buf[64];
            std::snprintf(buf, sizeof buf, "%s %.1f", st, median(it->second));
            stages += (stages.empty() ? "" : ", ") + std::string(buf);
        }
        std::printf("| %s | %s | %.1f | %.1f | %.1f | %s | %.2f | %.1f |\n", e.panel, e.field, median(ms),
                    *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()),
                    stages.empty() ? "none" : stages.c_str(), median(rest), median(ms) / median(refs));
    }
    std::printf("reference workload (one-thread 3 x 3 cv::filter2D, 1024 x 1024 float): median %.2f ms over %zu runs between the "
                "panels' runs\n",
                median(refs), refs.size());

    if (auto pf = args.value("profile")) {
        const std::string tmp =
            (std::filesystem::temp_directory_path() / ("sarsnap-bench-workbench-" + std::to_string(getpid()) + ".perf")).string();
        std::vector<ProfiledCase> cases;
        for (const PanelEdit& e : edits) {
            ProfiledCase c;
            c.name = std::string(e.panel) + " (" + e.field + ")";
            cases.push_back(c);
        }
        PerfSession perf(tmp);
        if (!perf.available()) {
            std::printf("\nprofile: not available (%s)\n", perf.why().c_str());
        } else {
            for (std::size_t i = 0; i < edits.size(); ++i) {
                SnapshotRequest edited = base, undone = base;
                edits[i].edit(edited);
                if (std::string(edits[i].panel) == "blur (kernel)") undone.params.blur.noneAboveDeg = 90;
                if (std::string(edits[i].panel) == "blur (large kernel)")
                    undone.params.blur.narrowBelowDeg = undone.params.blur.noneAboveDeg = 90;
                pipe.run(undone);
                const StageClock clock;
                for (int k = 0; k < runs; ++k) {
                    clock.stage("rest (validation, keys)"); // until the first stage that re-runs
                    pipe.run(k % 2 == 0 ? edited : undone, &clock);
                    clock.end();
                }
                cases[i].marks = clock.marks();
            }
            perf.finish(cases);
            const std::string md = profileMarkdown(cases);
            std::printf("\nprofile (perf record, all threads, samples attributed to the stage running; top 5 per stage):\n\n%s",
                        md.c_str());
            std::ofstream out(*pf);
            out << "# sarsnap-cli bench-workbench: profile summary\n\n" << md;
            if (!out) throw InputError("--profile " + *pf + ": cannot write");
        }
    }
    return 0;
}

} // namespace sarsnap::cli
