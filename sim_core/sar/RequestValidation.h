#pragma once
// Every field of a snapshot request checked once, before any stage runs: the CLI, the GUI's
// request model and the pipeline all call validateRequest, and the GUI's editors take their
// ranges from the same field table (sar/RequestFields.h), so a value the editor offers is a
// value the core accepts.
// Nothing is clamped silently: a value outside its range is refused with the field, the value
// and the allowed range. The ranges also bound the cost of a request (no parameter can make a
// snapshot run for minutes: ray sampling, supersampling and kernel sizes are capped).
#include "sar/RequestFields.h"
#include "sar/SnapshotRequest.h"

#include <string>
#include <vector>

namespace sarsnap::core {

class RadarModeTable;
class Scene;

/// Every problem of the request, each naming the field, the value and what is allowed (empty when
/// the request is valid). Scene-free: patch and ownship coordinates, range to the patch, grid and
/// scale against the request's limits, every effect parameter, kernel sizes and sums, the TLU's
/// length and values, and the radar mode when a mode table is given.
std::vector<std::string> requestProblems(const SnapshotRequest& r, const RadarModeTable* modes = nullptr);

/// Throws InputError listing every problem ("request: FIELD: ..."; one per line) when there is any.
void validateRequest(const SnapshotRequest& r, const RadarModeTable* modes = nullptr);

/// The rules that need the scene: the ownship above the terrain at its position. Throws InputError
/// naming both heights.
void validateAgainstScene(const PatchRequest& patch, const Scene& scene);

} // namespace sarsnap::core
