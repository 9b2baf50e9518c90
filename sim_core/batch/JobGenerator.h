#pragma once
// A generator spec: the product of lists of patch centres, scales, ranges, bearings, altitudes,
// headings, modes, fidelity presets, sensors and seeds, in a stable order (docs/experimenter.md "Batch runs"):
//
//   {"generate": {
//      "scene": "default",                     // or {"dem": PATH, "features": [PATH, ...]}
//      "centers": [[LAT, LON], ...],           // or "area": {"south","west","north","east","stepNmi"}
//      "scalesNmi": [0.65, 1.3], "rangesNmi": [10], "bearingsDeg": [0, 90], "altitudesFt": [5000],
//      "headingsDeg": [...],                   // optional: default broadside, bearing + 90
//      "modes": ["map"], "fidelities": ["default"], "sensors": ["sar"], "seeds": [1],
//      "grid": 256},                           // optional, else the scene's
//    "request": {...}}                         // optional: fields every job shares (e.g. params)
//
// Order: nested loops in the order listed, the first outermost (centres, then scales, ranges,
// bearings, altitudes, headings, modes, fidelities, sensors, seeds innermost). Area centres go
// south to north, and west to east within a row, stepNmi apart (north-south exactly, east-west
// at each row's latitude). Job i has the id "g" + i with 7 digits (g0000000).
#include "batch/BatchJob.h"

#include <vector>

namespace sarsnap::core {

/// The most jobs one spec may expand to.
inline constexpr std::size_t kMaxGeneratedJobs = 10000000;

/// Expands `spec` (read from `file`; relative scene paths are relative to `baseDir`). InputError
/// naming the file and field for a bad spec (empty list, a number out of type, unknown key).
std::vector<BatchJob> generateJobs(const Json& spec, const std::string& file, const std::string& baseDir);

} // namespace sarsnap::core
