#pragma once
// Parameter sweeps (the experimenter's research runs): every combination of a few request fields' values
// on one base request and seed, through one SnapshotPipeline.
//
// API summary. parseSweepAxis("farShore.pixels=1,3,5") reads one --vary: a request JSON path
// (a params section may be named without "params."; "params.farShore.pixels" is the same) and
// its values (JSON numbers, true/false, [lists], or bare words such as mode names).
// sweepCombinations() expands the axes into every combination (the product of their counts) and
// validates each request through the request reader and sar/RequestValidation before any work,
// refusing a bad one with the field, the value and the allowed range. runSweep() runs the base
// request and then every combination on one pipeline, ordered so that the fields of the latest
// stages vary fastest (a blur or noise sweep re-runs only blur and noise: its timings say
// "cached" for the rest); with SweepOptions::reuseStages false every run starts from scratch (for
// comparison). Each run keeps its displayed image (gain applied, what its PNG holds), its stage
// timings, ImageStats and its difference from the base run. With an output folder it writes
// base.png and run_NNN.png (each atomically, as it finishes), contact_sheet.png (labelled
// thumbnails), sweep.csv (one row per run, the base first) and sweep_request.json (the base
// request); sweepOutputPaths() lists them for the outputs-are-inputs check. A Progress reports
// the whole sweep's percentage and cancels between and inside runs (Cancelled is thrown; the
// images written so far stay).
#include "base/Progress.h"
#include "sar/Snapshot.h"
#include "sar/SnapshotRequest.h"
#include "scene/Scene.h"
#include "study/ImageStats.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace sarsnap::core {

class RadarModeTable;

/// One varied field.
struct SweepAxis {
    std::string field; ///< as given ("farShore.pixels"): the CSV column and label
    std::string path;  ///< the request path ("params.farShore.pixels")
    std::vector<nlohmann::json> values;
    std::vector<std::string> texts; ///< the values as given, for labels and the CSV
};

/// Reads "FIELD=V1,V2,...". Commas inside [...] belong to a list value. Throws InputError for a
/// missing '=', an empty value, a value list of more than 1000, or a scene field.
SweepAxis parseSweepAxis(const std::string& spec);
/// "farShore.pixels" -> "params.farShore.pixels"; request paths ("patch.grid", "seed",
/// "params.blur.noneAboveDeg") as they are.
std::string sweepFieldPath(const std::string& field);
/// The pipeline stage a request path first changes (0 geometry/other, 1 planView, 2 shadow,
/// 3 incidence/brightening/farShore, 4 blur, 5 noise/mode/seed, 6 gain): sweeps vary the later
/// stages fastest.
int sweepStageRank(const std::string& path);

/// One combination: the axes' value indices (in the axes' order) and its request.
struct SweepCombination {
    std::vector<std::size_t> valueIndex;
    SnapshotRequest request;
};

/// Every combination of the axes' values on `base`, in run order (the latest stage's field
/// fastest), each validated (request reader: field types and names; validateRequest with `modes`
/// when given). Throws InputError naming the combination ("--vary farShore.pixels=99: ...").
/// Refuses no axes, a field varied twice, and more than 1000 combinations.
std::vector<SweepCombination> sweepCombinations(const SnapshotRequest& base, const std::vector<SweepAxis>& axes,
                                                const RadarModeTable* modes = nullptr);

struct SweepOptions {
    bool reuseStages = true;       ///< one pipeline for every run (false: a fresh pipeline per run)
    int thumbnailPx = 256;         ///< contact-sheet thumbnail side, pixels
    double changedTolerance = 0.0; ///< |difference| above this counts as changed, grey levels
};

struct SweepRun {
    std::string name;                ///< "base", "run_001", ...
    std::vector<std::string> values; ///< the axes' value texts (the base: its own values)
    SnapshotRequest request;
    cv::Mat image; ///< CV_8U, displayed (gain applied): what its PNG holds
    std::vector<StageTiming> timings;
    double totalMs = 0.0;
    ImageStats stats;
    ImageDifference vsBase; ///< image - base image (zero for the base; NaN for another grid)
    std::string paramsHash; ///< snapshotParamsHash
};

struct SweepResult {
    std::vector<SweepAxis> axes;
    SweepRun base;
    std::vector<SweepRun> runs;     ///< in run order
    cv::Mat contactSheet;           ///< CV_8UC3
    std::vector<std::string> files; ///< written, when an output folder was given
    double totalMs = 0.0;
};

/// The files runSweep writes into `dir` for `runs` combinations.
std::vector<std::string> sweepOutputPaths(const std::string& dir, std::size_t runs);

/// Runs the sweep (see the summary). `outDir` empty: nothing is written. Throws InputError before
/// any run for a bad combination (sweepCombinations), Cancelled when `progress` asks to stop.
SweepResult runSweep(std::shared_ptr<const Scene> scene, const SnapshotRequest& base, const std::vector<SweepAxis>& axes,
                     const std::string& outDir, const SweepOptions& options = {}, const Progress* progress = nullptr);

/// The contact sheet of runs: thumbnails of `thumbnailPx` in a near-square grid, each labelled
/// below with its name and "FIELD=VALUE" per axis.
cv::Mat contactSheet(const SweepRun& base, const std::vector<SweepRun>& runs, const std::vector<SweepAxis>& axes, int thumbnailPx);

/// The CSV text (header + the base + one row per run); columns in docs/experimenter.md.
std::string sweepCsv(const SweepResult& r);

/// The stage columns of the CSV, in pipeline order.
const std::vector<std::string>& sweepStageNames();

} // namespace sarsnap::core
