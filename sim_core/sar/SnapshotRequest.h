#pragma once
// A snapshot request: scene, patch, ownship, radar mode, seed, fidelity and every effect
// parameter. One JSON schema for `sarsnap-cli snapshot --params` and the GUI's session file,
// read and written field by field from the table of sar/RequestFields.h.
#include "patch/PatchGeometry.h"
#include "sar/RadarModes.h"
#include "sar/SnapshotParams.h"
#include "scene/SceneRef.h"
#include "sensors/Environment.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sarsnap::core {

/// The report's two ways to build the radar's plan view: "high-density" (the full DEM and every
/// feature, SAR-only ones included; the default, and what every earlier snapshot was) or
/// "correlated" (the elevation sampled from the visual database's decimated terrain mesh, and only
/// the features the visual database holds), so that SAR and out-the-window views agree exactly.
enum class Correlation { HighDensity, Correlated };
const char* correlationName(Correlation c);
/// "high-density" or "correlated"; throws InputError naming the allowed values otherwise.
Correlation parseCorrelation(const std::string& name);

struct SnapshotRequest {
    SceneRef scene;
    PatchRequest patch;
    std::string mode = "map";
    std::uint64_t seed = 1;
    Fidelity fidelity = Fidelity::Default;
    SnapshotParams params = paramsFor(Fidelity::Default);
    GeometryLimits limits;
    SensorSet sensors;       ///< "sensors": which plan views to make ("sar,visual,ir")
    Environment environment; ///< "environment": time, air, humidity, wind, cloud, IR band
    Correlation correlation = Correlation::HighDensity;
    /// Triangle budget of the visual database's terrain mesh (out-the-window view; correlated
    /// mode's plan view). The AVTS image generator's 4,000 by default.
    int polygons = 4000;
    /// "preset": the name of the effect preset the parameters came from (study/EffectPreset.h);
    /// a label only (the parameters are all in "params"), written only when set.
    std::string preset;
    /// "radarModes": the request's own values for modes of the radar-mode table (written only
    /// when set). params.noise's sigma/threshold, when set, still win for the request's mode.
    std::map<std::string, RadarModeValues> radarModes;
};

/// The request's radar mode from `table` with the request's radarModes values applied
/// (InputError for an unknown mode).
RadarMode modeOf(const RadarModeTable& table, const SnapshotRequest& r);

/// The request as JSON (every parameter written out, so a saved session is complete).
nlohmann::json requestToJson(const SnapshotRequest& r);

/// Reads a request; fields absent keep the values already in `base` (so the CLI can layer a
/// file over scene defaults and options over the file). The fidelity preset is applied first,
/// then explicit "params" fields override its knobs. Errors name `file` and the field.
SnapshotRequest requestFromJson(const nlohmann::json& j, const std::string& file, SnapshotRequest base = {});
/// Reads a request file (see requestJsonOf: a snapshot's summary JSON does too).
SnapshotRequest readRequestFile(const std::string& path, SnapshotRequest base = {});
/// The request in a request file's JSON: the JSON itself, or the "request" of a snapshot's
/// summary JSON (PREFIX.json written beside its image), so a snapshot can be made again from
/// its own JSON.
nlohmann::json requestJsonOf(nlohmann::json j);
void writeRequestFile(const SnapshotRequest& r, const std::string& path);

/// JSON of the parameter groups only ("params" of the request JSON; presets compare these).
nlohmann::json paramsToJson(const SnapshotParams& p);

} // namespace sarsnap::core
