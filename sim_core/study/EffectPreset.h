#pragma once
// Effect presets: named parameter sets of the request schema's effect sections, for the
// experimenter's workbench.
//
// API summary. An EffectPreset is a name plus a SnapshotParams whose effect sections count:
// planView (supersample, texture), shadow (rays, intrapatch grid, curvature, k-factor, sweep,
// ray sampling, smoothing kernel: the fidelity knobs), incidence (k1, k2, TLU, collimated),
// brightening, farShore, blur (both kernels and the squint thresholds) and noise (sigma,
// threshold). The display gain is not part of a preset (it never re-simulates), nor are the
// radar-mode table and the IR thermal tables: the request cannot carry them (they are resource
// files), so a preset names noise by its sigma/threshold override only. Presets are JSON files
// {"preset": NAME, "params": {SECTION: {...}}} whose sections use the request's own key names
// (a section or field absent keeps the "defaults" value); loadPreset()/presetFromJson() check
// every field through sar/RequestValidation and refuse a bad one naming file, field, value and
// range; savePreset() writes atomically and refuses the built-in names. builtInPresets() holds
// the read-only "defaults" (the default fidelity) and "report 1989" (the report's sampling:
// 9 rays, 32 x 32 intrapatch grid, flat earth). applyPreset() copies the sections into a request
// and records the preset's name in SnapshotRequest::preset (the snapshot summary and the GUI
// history show it); resetSection()/resetAll() put sections back to a preset's values;
// parameterDifferences() lists the fields two parameter sets differ in (the A/B "changed
// parameters" list); effectiveParamsHash() is a stable FNV-1a 64 hash (16 hex digits) of the
// canonical JSON of the effect sections with the noise's "-1 = the mode's value" resolved, so
// equal hashes mean equal simulation parameters.
#include "sar/RadarModes.h"
#include "sar/Snapshot.h"
#include "sar/SnapshotParams.h"
#include "sar/SnapshotRequest.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sarsnap::core {

/// The effect sections of a request's "params", in pipeline order (earliest stage first).
enum class EffectSection { PlanView, Shadow, Incidence, Brightening, FarShore, Blur, Noise };
/// Every section, in pipeline order.
const std::vector<EffectSection>& effectSections();
/// The section's key in the request JSON ("planView", "shadow", ..., "noise").
const char* sectionKey(EffectSection s);
/// The section named by its request key; throws InputError listing the keys otherwise.
EffectSection parseSection(const std::string& key);

struct EffectPreset {
    std::string name;      ///< shown in the GUI and stored with each snapshot
    SnapshotParams params; ///< the effect sections count; gain is ignored
    bool builtIn = false;  ///< "defaults" and "report 1989": read-only
};

/// The built-in presets: "defaults" and "report 1989".
const std::vector<EffectPreset>& builtInPresets();
/// Whether `name` is a built-in preset's name.
bool isBuiltInPreset(const std::string& name);
/// The built-in preset of that name; throws InputError listing the names otherwise.
const EffectPreset& builtInPreset(const std::string& name);

/// {"preset": name, "params": {every effect section, every field}}.
nlohmann::json presetToJson(const EffectPreset& p);
/// Reads a preset; absent sections/fields keep the "defaults" values. Refuses unknown keys, the
/// gain section, a built-in name, and every out-of-range value (all problems, one per line, each
/// "FILE: params.SECTION.FIELD: value is not allowed: must be RANGE").
EffectPreset presetFromJson(const nlohmann::json& j, const std::string& file);
/// presetFromJson of a file (InputError naming the file when unreadable).
EffectPreset loadPreset(const std::string& path);
/// A built-in name, or else a preset file's path.
EffectPreset resolvePreset(const std::string& nameOrPath);
/// Validates and writes the preset atomically (base/AtomicFiles). Refuses a built-in preset or
/// name (they are read-only) and an empty name.
void savePreset(const EffectPreset& p, const std::string& path);

/// Every effect-section problem of `params` (validation messages naming `file` and the field).
std::vector<std::string> presetProblems(const SnapshotParams& params, const std::string& file);

/// A preset holding the request's current effect sections under `name`.
EffectPreset presetFromRequest(const SnapshotRequest& r, const std::string& name);
/// Copies the preset's effect sections into the request (gain and everything else stay) and sets
/// r.preset to its name.
void applyPreset(const EffectPreset& p, SnapshotRequest& r);
/// The suffix a request's preset name carries once its effect sections differ from the preset.
inline constexpr const char* kPresetEditedSuffix = " (edited)";
/// `name` without kPresetEditedSuffix.
std::string presetBaseName(const std::string& name);
/// The preset name a request with `params` records, starting from preset `p`: p.name while the
/// effect sections equal p's, p.name + kPresetEditedSuffix once they differ, so a snapshot never
/// claims a preset whose parameters it no longer has.
std::string recordedPresetName(const EffectPreset& p, const SnapshotParams& params);
/// Puts one section of `params` back to `from`'s values (the "defaults" preset unless given).
void resetSection(SnapshotParams& params, EffectSection s, const SnapshotParams& from = builtInPreset("defaults").params);
/// Puts every effect section back (gain stays).
void resetAll(SnapshotParams& params, const SnapshotParams& from = builtInPreset("defaults").params);

/// One field two parameter sets differ in. `field` is the request path
/// ("params.blur.noneAboveDeg", "params.incidence.tlu[4]"; a list of different lengths is one
/// difference naming the list); values are compact JSON text.
struct ParamDifference {
    std::string field;
    std::string valueA, valueB;
};
/// The effect-section fields in which `a` and `b` differ, in request order (empty when equal).
std::vector<ParamDifference> parameterDifferences(const SnapshotParams& a, const SnapshotParams& b);

/// The effect sections as canonical JSON (keys sorted; numbers in their shortest round-trip form).
nlohmann::json effectParamsJson(const SnapshotParams& p);
/// The parameters with noise sigma/threshold "-1 = the mode's value" replaced by the values the
/// pipeline uses for `mode` (threshold: the mode's, else 16 grey levels).
SnapshotParams resolveNoise(const SnapshotParams& p, const RadarMode& mode);
/// FNV-1a 64 of effectParamsJson(p).dump(), as 16 lower-case hex digits. Pass resolved noise
/// (resolveNoise) to compare across modes; snapshotParamsHash does so for a finished snapshot.
std::string effectiveParamsHash(const SnapshotParams& p);
/// The hash of a snapshot's effective parameters (its noise sigma and threshold as used).
std::string snapshotParamsHash(const Snapshot& s);
/// FNV-1a 64 of any bytes, 16 hex digits.
std::string fnv1a64Hex(const std::string& bytes);

} // namespace sarsnap::core
