#pragma once
// Exercise files for the report's navigation-update task: a named list of trials, each a
// snapshot request (scene, patch, ownship, radar mode, preset, seed: the request file's own
// schema, sar/SnapshotRequest.h) and the targets a trainee must find in its image (name + WGS84
// point). Read with every field checked and the field named on refusal; written all or nothing.
//
// {
//   "exercise": "Harbour and town",
//   "trials": [
//     { "name": "town from the south-west",
//       "request": { "scene": "default", "patch": {...}, "ownship": {...}, "mode": "map",
//                    "fidelity": "default", "seed": 1 },
//       "targets": [ { "name": "north end of the bridge", "lat": 47.06, "lon": -40.02 } ],
//       "correlation": null }            // reserved for the multisensor correlation mode
//   ]
// }
#include "base/Geo.h"
#include "base/JsonUtil.h"
#include "sar/SnapshotRequest.h"

#include <string>
#include <vector>

namespace sarsnap::core {

struct ExerciseTarget {
    std::string name; ///< what the prompt names ("the north end of the bridge")
    LatLon position;  ///< WGS84 degrees
};

struct ExerciseTrial {
    std::string name;
    SnapshotRequest request;
    std::vector<ExerciseTarget> targets;
    std::string correlation; ///< reserved (empty: none)
};

struct Exercise {
    std::string name;
    std::vector<ExerciseTrial> trials;
};

/// Parses and checks an exercise. Scene paths in the requests are taken relative to the file's
/// folder. Refusals are InputError naming the file and the field, e.g.
/// `ex.json: trials[1].targets[0] (bridge): 47.2, -40.0 lies outside the patch`.
Exercise exerciseFromJson(const Json& j, const std::string& file);
Exercise readExerciseFile(const std::string& path);
Json exerciseToJson(const Exercise& e);
/// Writes the file all or nothing (base/AtomicFiles.h).
void writeExerciseFile(const Exercise& e, const std::string& path);

/// Whether a WGS84 point lies inside the request's patch, and its pixel position (row, col,
/// pixel centres at +0.5) on the patch grid.
bool targetInPatch(const SnapshotRequest& r, LatLon p, double* row = nullptr, double* col = nullptr);

/// A short stable hash (16 hex digits, FNV-1a 64 of the request's JSON) naming the exact
/// parameters a trial image was made with.
std::string requestHash(const SnapshotRequest& r);

/// A file-name-safe form of a trial name ("Town from the SW" -> "town_from_the_sw").
std::string slug(const std::string& name);

} // namespace sarsnap::core
