#pragma once
// Trainees' answers to exercise trials: one record per confirmed answer, appended to a CSV file
// and a JSON-lines file (each rewritten whole through a temporary and a rename, so a crash or a
// kill leaves every earlier answer intact and loses at most the one in progress), read back
// from either, and summarised per trainee and per trial (median and 90th percentile of the
// ground error and of the time to answer).
#include "base/Geo.h"

#include <string>
#include <vector>

namespace sarsnap::core {

struct TrialResult {
    std::string trainee, exercise, trial, target;
    LatLon truth, answer;                    ///< WGS84 degrees
    double errorM = 0;                       ///< geodesic ground distance answer -> truth, metres
    double errorPx = 0;                      ///< the same in image pixels (errorM / pixel size)
    double timeS = 0;                        ///< from the image shown to the answer confirmed, seconds
    double gainSlope = 1, gainIntercept = 0; ///< the display gain the trainee ended with
    double zoom = 1;                         ///< the image zoom the trainee ended with
    std::string paramsHash;                  ///< exercise/Exercise.h requestHash of the trial's request
    std::string utc;                         ///< when confirmed, ISO 8601 UTC
};

/// The CSV header line (no newline).
std::string resultsCsvHeader();

/// Appends `r` to `csvPath` and `jsonlPath` (either may be empty to skip it). Each file is
/// read, extended and renamed into place whole. Throws InputError naming the file.
void appendResult(const TrialResult& r, const std::string& csvPath, const std::string& jsonlPath);

/// Reads results from a .jsonl (one JSON object a line) or .csv file (by extension). Throws
/// InputError naming the file and line of anything unreadable.
std::vector<TrialResult> readResults(const std::string& path);

struct ResultSummary {
    std::string key; ///< trainee id, or "exercise / trial"
    int answers = 0;
    double medianErrorM = 0, p90ErrorM = 0;
    double medianTimeS = 0, p90TimeS = 0;
};

/// Percentile (0..100) by linear interpolation between order statistics (as numpy's default).
double percentile(std::vector<double> values, double pct);

std::vector<ResultSummary> summarizeByTrainee(const std::vector<TrialResult>& results);
std::vector<ResultSummary> summarizeByTrial(const std::vector<TrialResult>& results);

/// Current time as ISO 8601 UTC ("2026-12-13T10:20:30Z").
std::string utcNow();

} // namespace sarsnap::core
