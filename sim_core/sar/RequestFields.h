#pragma once
// Every field of a snapshot request, declared once (RequestFields.cpp): its JSON path, type,
// allowed values, unit, one-line description and the pipeline stage it invalidates. From this
// one table come the request JSON (read and write), the range checks of validateRequest, the
// GUI's editors (bound by path), `sarsnap-cli params`, and the stage cache keys of the
// pipeline. A field's default is the initialiser of its struct member (SnapshotRequest{}),
// read off a default request, so it is written nowhere else.
#include "sar/SnapshotRequest.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sarsnap::core {

class JsonField;

enum class FieldType {
    Number,  ///< a real number in [min, max] (or the special value)
    Integer, ///< a whole number in [min, max] (or the special value)
    Boolean,
    Choice,     ///< one of `choices` (a string in the JSON)
    Text,       ///< a string, checked by its own rule
    NumberList, ///< an array of numbers (kernels, the TLU), checked by its own rule
    Object,     ///< a structured value (the scene, per-mode and per-material overrides)
};
const char* fieldTypeName(FieldType t);

/// The stages of a snapshot in the order they run: a field's change re-runs its stage and every
/// stage after it. Display fields re-run nothing (the receiver-gain LUT is applied live);
/// Sensors fields concern the visual and IR views only.
enum class Stage { Geometry, TerrainMesh, PlanView, Shadows, Incidence, Blur, Noise, Display, Sensors };
const char* stageName(Stage s);

struct RequestField {
    std::string path; ///< as the request JSON names it: "params.noise.sigma"
    FieldType type = FieldType::Number;
    double min = 0, max = 0;          ///< inclusive, in `unit` (Number, Integer)
    std::string unit;                 ///< "nmi", "ft", "deg", "m", "grey levels", "px", "" (a pure number)
    std::optional<double> special;    ///< one more allowed value outside [min, max] (e.g. -1)
    std::string specialMeaning;       ///< what that value means ("the radar mode's value")
    std::vector<std::string> choices; ///< Choice: the names, in the order of the enum's values
    double step = 1;                  ///< a meaningful increment for an editor (Number)
    Stage stage = Stage::Geometry;
    std::string description; ///< one line, for tooltips and `sarsnap-cli params`
    /// Written only when it differs from the default (so requests without it keep their JSON).
    bool optional = false;

    /// The field's value in the request's JSON form.
    std::function<nlohmann::json(const SnapshotRequest&)> toJson;
    /// Reads the field from its JSON value; errors name the file and the path (JsonField::fail).
    std::function<void(const JsonField&, SnapshotRequest&)> fromJson;
    /// Number, Integer, Boolean (0/1) and Choice (the index into `choices`) as a double, for
    /// range checks and generic editors; empty for the other types.
    std::function<double(const SnapshotRequest&)> number;
    std::function<void(SnapshotRequest&, double)> setNumber;

    bool isNumeric() const { return type == FieldType::Number || type == FieldType::Integer; }
    bool isScalar() const { return static_cast<bool>(number); }
    /// The JSON pointer of the path ("/params/noise/sigma").
    nlohmann::json::json_pointer pointer() const;
};

/// Every field, in the order they are read (fidelity before the params it presets).
const std::vector<RequestField>& requestFields();
/// The field at `path`; throws std::out_of_range for a name not in the table.
const RequestField& requestField(std::string_view path);
/// "0..255 grey levels, or -1 (the radar mode's value)"; for a choice "'a', 'b' or 'c'".
std::string describeRange(const RequestField& f);
/// Whether `v` is allowed by `f` (finite, in range or the special value, whole when integer).
bool inRange(const RequestField& f, double v);

/// The fields of a request that feed stage `s` and every stage before it, as one string: the
/// pipeline's cache key for `s` (equal keys, equal stage output). The terrain mesh's fields
/// count only for a correlated request (a high-density plan view does not read the mesh).
std::string stageKey(const SnapshotRequest& r, Stage s);
/// The fields whose path starts with `prefix` ("params.farShore."), as one string: the key of a
/// part of a stage.
std::string fieldsKey(const SnapshotRequest& r, std::string_view prefix);

/// The table as `sarsnap-cli params --json` prints it: one object per field with its path,
/// type, default, range, unit, stage and description.
nlohmann::json fieldsJson();

} // namespace sarsnap::core
