// sarsnap-cli exercise check|render|score: exercise files (sim_core exercise/) on the command line.
#include "Commands.h"

#include "base/AtomicFiles.h"
#include "base/Error.h"
#include "base/JsonUtil.h"
#include "CliArgs.h"
#include "exercise/Exercise.h"
#include "exercise/ExerciseResults.h"
#include "output/SnapshotWriter.h"
#include "sar/SnapshotPipeline.h"
#include "scene/Scene.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace sarsnap::cli {

using namespace core;

namespace {

const char* kHelp = "usage: sarsnap-cli exercise check FILE\n"
                    "       sarsnap-cli exercise render FILE --out DIR\n"
                    "       sarsnap-cli exercise score RESULTS.jsonl|RESULTS.csv\n"
                    "check   reads and checks an exercise file (every trial's request, scene and targets)\n"
                    "render  pre-renders every trial: DIR/NN_<trial>.png/.tif/.json and DIR/index.json (targets with their\n"
                    "        pixel positions, the parameters hash)\n"
                    "score   per-trainee and per-trial summaries of a results file: answers, median and 90th percentile\n"
                    "        ground error (m) and time to answer (s)\n";

int check(const std::string& file)
{
    const Exercise e = readExerciseFile(file);
    std::printf("exercise '%s': %zu trials\n", e.name.c_str(), e.trials.size());
    for (const auto& t : e.trials) {
        std::printf("  %-32s %zu target(s), grid %d, scale %.2f nmi, mode %s, seed %llu, hash %s\n", t.name.c_str(), t.targets.size(),
                    t.request.patch.grid, t.request.patch.scaleNmi, t.request.mode.c_str(), static_cast<unsigned long long>(t.request.seed),
                    requestHash(t.request).c_str());
    }
    return 0;
}

int render(const std::string& file, const std::string& dir)
{
    const Exercise e = readExerciseFile(file);
    std::filesystem::create_directories(dir);
    std::map<std::string, std::shared_ptr<SnapshotPipeline>> pipelines; // one per scene
    Json index = {{"exercise", e.name}, {"source", file}, {"trials", Json::array()}};
    int i = 0;
    for (const auto& t : e.trials) {
        ++i;
        char num[16]; // room for any int, so the name is never cut (-Wformat-truncation)
        std::snprintf(num, sizeof num, "%02d", i);
        const std::string prefix = (std::filesystem::path(dir) / (std::string(num) + "_" + slug(t.name))).string();
        const SceneRef& ref = t.request.scene;
        std::vector<std::string> inputs = {file, ref.manifest, ref.dem};
        inputs.insert(inputs.end(), ref.features.begin(), ref.features.end());
        refuseOutputsThatAreInputs(snapshotOutputPaths(prefix, false), inputs);
        const std::string key = ref.manifest + "|" + ref.dem;
        auto& p = pipelines[key];
        if (!p) p = std::make_shared<SnapshotPipeline>(Scene::load(ref));
        const Snapshot snap = p->run(t.request);
        const auto files = writeSnapshot(snap, prefix, false);
        Json targets = Json::array();
        for (const auto& g : t.targets) {
            double row = 0, col = 0;
            targetInPatch(t.request, g.position, &row, &col);
            targets.push_back({{"name", g.name}, {"lat", g.position.latDeg}, {"lon", g.position.lonDeg}, {"row", row}, {"col", col}});
        }
        index["trials"].push_back({{"name", t.name},
                                   {"image", std::filesystem::path(prefix + ".png").filename().string()},
                                   {"paramsHash", requestHash(t.request)},
                                   {"targets", targets}});
        std::printf("%-32s %s.png (%.0f ms)\n", t.name.c_str(), prefix.c_str(), snap.totalMs);
    }
    const std::string indexPath = (std::filesystem::path(dir) / "index.json").string();
    AtomicFiles files;
    const std::string temp = files.add(indexPath);
    {
        std::ofstream out(temp, std::ios::binary);
        out << index.dump(2) << "\n";
        out.close();
        if (!out) throw InputError(describe(indexPath, "", "cannot write"));
    }
    files.commit();
    std::printf("wrote %s\n", indexPath.c_str());
    return 0;
}

void printTable(const char* title, const std::vector<ResultSummary>& rows)
{
    std::printf("%s\n", title);
    std::printf("  %-40s %7s %12s %12s %10s %10s\n", "", "answers", "median m", "p90 m", "median s", "p90 s");
    for (const auto& r : rows)
        std::printf("  %-40s %7d %12.1f %12.1f %10.1f %10.1f\n", r.key.c_str(), r.answers, r.medianErrorM, r.p90ErrorM, r.medianTimeS,
                    r.p90TimeS);
}

int score(const std::string& file)
{
    const auto results = readResults(file);
    std::printf("%zu %s in %s\n", results.size(), results.size() == 1 ? "answer" : "answers", file.c_str());
    printTable("per trainee", summarizeByTrainee(results));
    printTable("per trial", summarizeByTrial(results));
    return 0;
}

} // namespace

int exerciseCommand(const std::vector<std::string>& argv)
{
    const CliArgs args(argv, {"out"}, {"help"});
    const auto& pos = args.positional();
    if (args.flag("help") || pos.empty()) {
        std::cout << kHelp;
        return args.flag("help") ? 0 : 2;
    }
    const std::string& sub = pos[0];
    if (sub != "check" && sub != "render" && sub != "score")
        throw InputError("exercise: unknown sub-command '" + sub + "' (check, render, score)");
    if (pos.size() != 2) throw InputError("exercise " + sub + ": give exactly one file (see --help)");
    if (sub == "check") return check(pos[1]);
    if (sub == "render") {
        const auto out = args.value("out");
        if (!out) throw InputError("exercise render: option --out DIR is required");
        return render(pos[1], *out);
    }
    if (sub == "score") return score(pos[1]);
    throw InputError("exercise: unknown sub-command '" + sub + "' (check, render, score)");
}

} // namespace sarsnap::cli
