#include "sar/RequestFields.h"

#include "base/Error.h"
#include "base/JsonUtil.h"
#include "patch/TerrainMesh.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace sarsnap::core {

namespace {

/// The member a field reads and writes; a generic lambda serves const and non-const requests.
#define AT(member)                                                                                                                         \
    [](auto& r) -> auto& { return r.member; }

template <class Ref> using ValueOf = std::remove_cvref_t<decltype(std::declval<Ref>()(std::declval<SnapshotRequest&>()))>;

std::string num(double v)
{
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

std::string orList(const std::vector<std::string>& names)
{
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("'" + names[i] + "'");
    return s;
}

/// A declaration being built: the table below reads as one line per field.
struct Decl {
    RequestField f;
    Decl&& range(double min, double max, std::string unit = {}) &&
    {
        f.min = min;
        f.max = max;
        f.unit = std::move(unit);
        return std::move(*this);
    }
    Decl&& orSpecial(double v, std::string meaning) &&
    {
        f.special = v;
        f.specialMeaning = std::move(meaning);
        return std::move(*this);
    }
    Decl&& step(double s) &&
    {
        f.step = s;
        return std::move(*this);
    }
    Decl&& then(std::function<void(SnapshotRequest&)> after) &&
    {
        f.fromJson = [read = std::move(f.fromJson), after = std::move(after)](const JsonField& j, SnapshotRequest& r) {
            read(j, r);
            after(r);
        };
        return std::move(*this);
    }
    operator RequestField() && { return std::move(f); }
};

/// A field of a plain type: the type, JSON mapping and numeric access follow from the member's.
template <class Ref> Decl field(std::string path, Ref ref, Stage stage, std::string description)
{
    using T = ValueOf<Ref>;
    Decl d;
    RequestField& f = d.f;
    f.path = std::move(path);
    f.stage = stage;
    f.description = std::move(description);
    f.toJson = [ref](const SnapshotRequest& r) { return Json(ref(r)); };
    if constexpr (std::is_same_v<T, bool>) {
        f.type = FieldType::Boolean;
        f.fromJson = [ref](const JsonField& j, SnapshotRequest& r) { ref(r) = j.boolean(); };
        f.number = [ref](const SnapshotRequest& r) { return ref(r) ? 1.0 : 0.0; };
        f.setNumber = [ref](SnapshotRequest& r, double v) { ref(r) = v != 0; };
    } else if constexpr (std::is_same_v<T, int>) {
        f.type = FieldType::Integer;
        f.fromJson = [ref](const JsonField& j, SnapshotRequest& r) { ref(r) = j.integer(); };
        f.number = [ref](const SnapshotRequest& r) { return static_cast<double>(ref(r)); };
        f.setNumber = [ref](SnapshotRequest& r, double v) { ref(r) = static_cast<int>(std::lround(v)); };
    } else if constexpr (std::is_same_v<T, double>) {
        f.type = FieldType::Number;
        f.fromJson = [ref](const JsonField& j, SnapshotRequest& r) { ref(r) = j.num(); };
        f.number = [ref](const SnapshotRequest& r) { return ref(r); };
        f.setNumber = [ref](SnapshotRequest& r, double v) { ref(r) = v; };
    } else if constexpr (std::is_same_v<T, std::string>) {
        f.type = FieldType::Text;
        f.fromJson = [ref](const JsonField& j, SnapshotRequest& r) { ref(r) = j.str(); };
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        f.type = FieldType::NumberList;
        f.fromJson = [ref](const JsonField& j, SnapshotRequest& r) {
            std::vector<double> v;
            // JSON has no NaN: a null or string here is refused by num() with the field named.
            for (std::size_t i = 0; i < j.size(); ++i) v.push_back(j[i].num());
            ref(r) = std::move(v);
        };
    } else {
        static_assert(sizeof(T) == 0, "declare this field with choice() or custom()"); // false, but only when instantiated
    }
    return d;
}

/// An enum stored as one of `names` (in the order of the enum's values).
template <class Ref> Decl choice(std::string path, Ref ref, std::vector<std::string> names, Stage stage, std::string description)
{
    using E = ValueOf<Ref>;
    Decl d;
    RequestField& f = d.f;
    f.path = std::move(path);
    f.type = FieldType::Choice;
    f.stage = stage;
    f.description = std::move(description);
    f.choices = names;
    f.toJson = [ref, names](const SnapshotRequest& r) {
        const auto i = static_cast<std::size_t>(ref(r));
        return i < names.size() ? Json(names[i]) : Json(static_cast<int>(i)); // an invalid value stays visible
    };
    f.fromJson = [ref, names](const JsonField& j, SnapshotRequest& r) {
        const std::string s = j.str();
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == s) {
                ref(r) = static_cast<E>(i);
                return;
            }
        j.fail("must be " + orList(names) + ", got '" + s + "'");
    };
    f.number = [ref](const SnapshotRequest& r) { return static_cast<double>(static_cast<int>(ref(r))); };
    f.setNumber = [ref, n = names.size()](SnapshotRequest& r, double v) {
        if (v >= 0 && v < static_cast<double>(n)) ref(r) = static_cast<E>(static_cast<int>(v));
    };
    f.min = 0;
    f.max = static_cast<double>(names.size()) - 1;
    return d;
}

/// A field with its own JSON form.
Decl custom(std::string path, FieldType type, Stage stage, std::string description, std::function<Json(const SnapshotRequest&)> toJson,
            std::function<void(const JsonField&, SnapshotRequest&)> fromJson)
{
    Decl d;
    d.f.path = std::move(path);
    d.f.type = type;
    d.f.stage = stage;
    d.f.description = std::move(description);
    d.f.toJson = std::move(toJson);
    d.f.fromJson = std::move(fromJson);
    return d;
}

template <class E, std::size_t N, class NameOf> std::vector<std::string> namesOf(const E (&values)[N], NameOf name)
{
    std::vector<std::string> v;
    for (E e : values) v.push_back(name(e));
    return v;
}

Json sceneJson(const SnapshotRequest& r)
{
    if (!r.scene.dem.empty()) return {{"dem", r.scene.dem}, {"features", r.scene.features}};
    return r.scene.manifest;
}

void readScene(const JsonField& s, SnapshotRequest& r)
{
    r.scene = {};
    if (s.isString()) {
        r.scene.manifest = s.str();
        return;
    }
    r.scene.dem = s["dem"].str();
    if (s.has("features"))
        for (std::size_t i = 0; i < s["features"].size(); ++i) r.scene.features.push_back(s["features"][i].str());
}

constexpr double kMaxSeed = 9.007199254740992e15; // 2^53: every seed a JSON number holds exactly

void readSeed(const JsonField& j, SnapshotRequest& r)
{
    const double s = j.num();
    if (s < 0 || s != std::floor(s) || s > kMaxSeed) j.fail("must be a non-negative integer (0.." + num(kMaxSeed) + ")");
    r.seed = static_cast<std::uint64_t>(s);
}

Json radarModesJson(const SnapshotRequest& r)
{
    if (r.radarModes.empty()) return nullptr;
    Json m = Json::object();
    for (const auto& [name, v] : r.radarModes) m[name] = {{"sigma", v.sigma}, {"threshold", v.threshold}};
    return m;
}

void readRadarModes(const JsonField& modes, SnapshotRequest& r)
{
    r.radarModes.clear();
    for (const std::string& name : modes.keys()) {
        const JsonField m = modes[name];
        for (const std::string& k : m.keys())
            if (k != "sigma" && k != "threshold" && k != "comment") m[k].fail("unknown field; known here: sigma, threshold");
        RadarModeValues v;
        v.sigma = m["sigma"].num();
        v.threshold = m.numOr("threshold", -1.0);
        r.radarModes[name] = v; // ranges and mode names: validateRequest
    }
}

Json thermalJson(const SnapshotRequest& r)
{
    if (r.environment.thermal.empty()) return nullptr;
    Json t = Json::object();
    for (const auto& [name, m] : r.environment.thermal) t[name] = thermalMaterialJson(m);
    return t;
}

void readThermal(const JsonField& t, SnapshotRequest& r)
{
    r.environment.thermal.clear();
    for (const std::string& name : t.keys()) r.environment.thermal[name] = parseThermalMaterial(t[name], name);
}

std::vector<RequestField> declare()
{
    using S = Stage;
    using T = FieldType;
    const GeometryLimits lim;
    const Fidelity fidelities[] = {Fidelity::Report1989, Fidelity::Fast, Fidelity::Default, Fidelity::Reference};
    const SweepKind sweeps[] = {SweepKind::Parallel, SweepKind::Radial, SweepKind::Wavefront};
    const WaterSource waters[] = {WaterSource::Either, WaterSource::Flag, WaterSource::Reflectivity};
    const IrBand bands[] = {IrBand::Lwir, IrBand::Mwir};
    const Correlation correlations[] = {Correlation::HighDensity, Correlation::Correlated};
    const std::string grey = "grey levels";
    // One line per field (clang-format off keeps it so).
    // clang-format off
    // Why these bounds (they are user-facing): ray sampling <= 8 and supersampling <= 4, beyond
    // which the cost grows without a visible change; kernels up to 9 x 15, the largest the
    // editor offers; sigma up to the whole 8-bit range. They also bound a request's cost.
    return {
        custom("scene", T::Object, S::Geometry, "the scene: a manifest path, or {\"dem\": path, \"features\": [paths]}", sceneJson, readScene),
        field("patch.lat", AT(patch.center.latDeg), S::Geometry, "patch centre latitude, WGS84").range(-90, 90, "deg").step(0.001),
        field("patch.lon", AT(patch.center.lonDeg), S::Geometry, "patch centre longitude, WGS84").range(-180, 180, "deg").step(0.001),
        field("patch.scaleNmi", AT(patch.scaleNmi), S::Geometry, "patch side (the report's 0.65, 1.3, 2.6)").range(lim.minScaleNmi, lim.maxScaleNmi, "nmi").step(0.05),
        field("patch.grid", AT(patch.grid), S::Geometry, "image pixels a side").range(lim.minGrid, lim.maxGrid, "px"),
        field("ownship.lat", AT(patch.ownship.position.latDeg), S::Geometry, "ownship latitude, WGS84").range(-90, 90, "deg").step(0.001),
        field("ownship.lon", AT(patch.ownship.position.lonDeg), S::Geometry, "ownship longitude, WGS84").range(-180, 180, "deg").step(0.001),
        field("ownship.altFt", AT(patch.ownship.altFt), S::Geometry, "ownship altitude above mean sea level").range(1, 100000, "ft").step(500),
        field("ownship.headingDeg", AT(patch.ownship.headingDeg), S::Geometry, "ownship true heading").range(-360, 720, "deg").step(5),
        field("mode", AT(mode), S::Noise, "radar mode of resources/radar_modes.json (its speckle sigma and threshold)"),
        [] {
            Decl d = custom("seed", T::Integer, S::Noise, "random seed of the speckle", [](const SnapshotRequest& r) { return Json(r.seed); },
                            readSeed).range(0, kMaxSeed);
            d.f.number = [](const SnapshotRequest& r) { return static_cast<double>(r.seed); };
            d.f.setNumber = [](SnapshotRequest& r, double v) {
                if (v >= 0 && v <= kMaxSeed) r.seed = static_cast<std::uint64_t>(v);
            };
            return RequestField(std::move(d));
        }(),
        choice("fidelity", AT(fidelity), namesOf(fidelities, fidelityName), S::PlanView,
               "preset of the accuracy knobs (shadow rays, intrapatch grid, curvature, sweep, supersampling), applied before params")
            .then([](SnapshotRequest& r) { applyFidelity(r.fidelity, r.params); }),
        field("maxRangeNmi", AT(limits.maxRangeNmi), S::Geometry, "the radar's range limit (the report's 40)").range(1, 250, "nmi"),
        field("params.planView.supersample", AT(params.planView.supersample), S::PlanView, "plan view at grid x this, then area-averaged").range(1, 4),
        field("params.planView.texture", AT(params.planView.texture), S::PlanView, "SAR-only texture modulation per material"),
        field("params.planView.smoothNormals", AT(params.planView.smoothNormals), S::PlanView,
              "terrain normals continuous across post lines (false: Horn on the bilinear pixels)"),
        field("params.shadow.rays", AT(params.shadow.rays), S::Shadows, "intervening-terrain rays across the near edge (report: 9)")
            .range(2, 4096).orSpecial(0, "one ray per column"),
        field("params.shadow.intrapatchGrid", AT(params.shadow.intrapatchGrid), S::Shadows, "intrapatch terrain samples a side (report: 32)")
            .range(2, 4096, "px").orSpecial(0, "the DEM at full resolution"),
        field("params.shadow.curvature", AT(params.shadow.curvature), S::Shadows, "earth curvature with refraction (false: the report's flat earth)"),
        field("params.shadow.kFactor", AT(params.shadow.kFactor), S::Shadows, "effective earth radius factor (4/3 for radar)").range(0.5, 4).step(0.01),
        field("params.shadow.reportDistance", AT(params.shadow.reportDistance), S::Shadows,
              "parallel sweep's tangent over the report's range-only distance (false: the true ground distance)"),
        choice("params.shadow.sweep", AT(params.shadow.sweep), namesOf(sweeps, sweepKindName), S::Shadows, "how intrapatch sweeps run"),
        field("params.shadow.raySamplesPerPost", AT(params.shadow.raySamplesPerPost), S::Shadows, "samples per DEM post spacing along rays (report: 1)")
            .range(0.1, 8).step(0.1),
        field("params.shadow.smoothRows", AT(params.shadow.smoothRows), S::Shadows, "shadow-mask low-pass kernel rows").range(1, 9),
        field("params.shadow.smoothCols", AT(params.shadow.smoothCols), S::Shadows, "shadow-mask low-pass kernel columns").range(1, 15),
        field("params.shadow.smoothKernel", AT(params.shadow.smoothKernel), S::Shadows, "shadow-mask low-pass weights, rows x cols, row-major"),
        field("params.incidence.k1", AT(params.incidence.k1), S::Incidence, "ambient illumination k1 of Ro = Ri (k1 + TLU(k2 I.N))").range(0, 4).step(0.05),
        field("params.incidence.k2", AT(params.incidence.k2), S::Incidence, "multiplicative illumination k2").range(0, 16).step(0.05),
        field("params.incidence.tlu", AT(params.incidence.tlu), S::Incidence, "TLU values at equally spaced inputs over 0..1 (2..1024 entries of 0..4)"),
        field("params.incidence.collimated", AT(params.incidence.collimated), S::Incidence, "one radar direction for every pixel (to compare with gdaldem)"),
        field("params.brightening.enabled", AT(params.brightening.enabled), S::Incidence, "vertical-surface brightening"),
        field("params.brightening.stepM", AT(params.brightening.stepM), S::Incidence, "a feature-height rise of at least this is a leading edge")
            .range(0.01, 1000, "m").step(0.5),
        field("params.brightening.pixels", AT(params.brightening.pixels), S::Incidence, "pixels brightened beyond each edge").range(0, 64, "px"),
        field("params.brightening.shift", AT(params.brightening.shift), S::Incidence, "brightened pixels multiplied by 2^shift").range(0, 8),
        field("params.farShore.enabled", AT(params.farShore.enabled), S::Incidence, "far-shore enhancement"),
        choice("params.farShore.waterSource", AT(params.farShore.waterSource), namesOf(waters, waterSourceName), S::Incidence,
               "what is water: the water flag, the report's reflectivity test, or either"),
        field("params.farShore.waterThreshold", AT(params.farShore.waterThreshold), S::Incidence, "pre-shadow reflectivity up to this is water (report: 3)")
            .range(0, 255, grey),
        field("params.farShore.pixels", AT(params.farShore.pixels), S::Incidence, "land pixels enhanced behind a water-to-land transition").range(0, 64, "px"),
        field("params.farShore.shift", AT(params.farShore.shift), S::Incidence, "enhanced pixels multiplied by 2^shift").range(0, 8),
        field("params.blur.narrowBelowDeg", AT(params.blur.narrowBelowDeg), S::Blur, "squint below this: the large kernel (report: 15)").range(0, 90, "deg"),
        field("params.blur.noneAboveDeg", AT(params.blur.noneAboveDeg), S::Blur, "squint above this: no blur (report: 60)").range(0, 90, "deg"),
        field("params.blur.largeRows", AT(params.blur.largeRows), S::Blur, "large blur kernel rows (report: 4)").range(1, 9),
        field("params.blur.largeCols", AT(params.blur.largeCols), S::Blur, "large blur kernel columns (report: 8)").range(1, 15),
        field("params.blur.largeKernel", AT(params.blur.largeKernel), S::Blur, "large blur kernel weights, rows x cols, row-major"),
        field("params.blur.smallRows", AT(params.blur.smallRows), S::Blur, "small blur kernel rows (report: 1)").range(1, 9),
        field("params.blur.smallCols", AT(params.blur.smallCols), S::Blur, "small blur kernel columns (report: 4)").range(1, 15),
        field("params.blur.smallKernel", AT(params.blur.smallKernel), S::Blur, "small blur kernel weights, rows x cols, row-major"),
        field("params.noise.sigma", AT(params.noise.sigma), S::Noise, "Rayleigh speckle scale")
            .range(0, 255, grey).orSpecial(-1, "the radar mode's value"),
        field("params.noise.threshold", AT(params.noise.threshold), S::Noise, "no speckle below this pre-noise intensity")
            .range(0, 255, grey).orSpecial(-1, "the radar mode's value"),
        field("params.gain.slope", AT(params.gain.slope), S::Display, "receiver gain: output grey levels per input level").range(0.01, 64).step(0.05),
        field("params.gain.intercept", AT(params.gain.intercept), S::Display, "receiver gain: the input level mapped to 0").range(-255, 255, grey),
        custom("sensors", T::Text, S::Sensors, "plan views to make: a comma-separated subset of sar, visual, ir",
               [](const SnapshotRequest& r) { return Json(sensorsText(r.sensors)); },
               [](const JsonField& j, SnapshotRequest& r) {
                   const std::string list = j.str();
                   try {
                       r.sensors = parseSensors(list, "sensors");
                   } catch (const InputError&) {
                       j.fail("'" + list + "' must be a comma-separated list of sar, visual, ir (at least one)");
                   }
               }),
        field("environment.time", AT(environment.time), S::Sensors, "ISO 8601 date and time (no zone: the patch's local mean solar time)"),
        field("environment.airTempC", AT(environment.airTempC), S::Sensors, "daily mean air temperature").range(-60, 60, "degC"),
        field("environment.airSwingK", AT(environment.airSwingK), S::Sensors, "diurnal range of the air temperature").range(0, 30, "K"),
        field("environment.humidityPct", AT(environment.humidityPct), S::Sensors, "relative humidity").range(0, 100, "%"),
        field("environment.windMs", AT(environment.windMs), S::Sensors, "wind speed at about 2 m").range(0, 40, "m/s").step(0.5),
        field("environment.cloud", AT(environment.cloud), S::Sensors, "cloud cover fraction, 0 clear to 1 overcast").range(0, 1).step(0.05),
        choice("environment.band", AT(environment.band), namesOf(bands, bandName), S::Sensors, "IR band: lwir 8-12 um, mwir 3-5 um"),
        [] {
            Decl d = custom("environment.thermal", T::Object, S::Sensors, "thermal-table entries by material, in place of resources/thermal.json's",
                            thermalJson, readThermal);
            d.f.optional = true;
            return RequestField(std::move(d));
        }(),
        choice("correlation", AT(correlation), namesOf(correlations, correlationName), S::PlanView,
               "high-density (full DEM, every feature) or correlated (the visual database's mesh and features)"),
        // At least the square's two triangles, at most a million (beyond it the mesh build and the
        // frame rate change, not the picture); the AVTS image generator had 4,000.
        field("polygons", AT(polygons), S::TerrainMesh, "triangle budget of the visual database's terrain mesh").range(2, kMaxPolygonBudget, "triangles"),
        [] {
            Decl d = field("preset", AT(preset), S::Display, "name of the effect preset the parameters came from (a label)");
            d.f.optional = true;
            d.f.toJson = [](const SnapshotRequest& r) { return r.preset.empty() ? Json(nullptr) : Json(r.preset); };
            return RequestField(std::move(d));
        }(),
        [] {
            Decl d = custom("radarModes", T::Object, S::Noise, "the request's own sigma and threshold for modes of the radar-mode table",
                            radarModesJson, readRadarModes);
            d.f.optional = true;
            return RequestField(std::move(d));
        }(),
    };
    // clang-format on
}

} // namespace

const char* fieldTypeName(FieldType t)
{
    switch (t) {
    case FieldType::Number: return "number";
    case FieldType::Integer: return "integer";
    case FieldType::Boolean: return "boolean";
    case FieldType::Choice: return "choice";
    case FieldType::Text: return "text";
    case FieldType::NumberList: return "number list";
    case FieldType::Object: return "object";
    }
    return "?";
}

const char* stageName(Stage s)
{
    switch (s) {
    case Stage::Geometry: return "geometry";
    case Stage::TerrainMesh: return "terrainMesh";
    case Stage::PlanView: return "planView";
    case Stage::Shadows: return "shadows";
    case Stage::Incidence: return "incidence";
    case Stage::Blur: return "blur";
    case Stage::Noise: return "noise";
    case Stage::Display: return "display";
    case Stage::Sensors: return "sensors";
    }
    return "?";
}

Json::json_pointer RequestField::pointer() const
{
    std::string p = "/" + path;
    for (char& c : p)
        if (c == '.') c = '/';
    return Json::json_pointer(p);
}

const std::vector<RequestField>& requestFields()
{
    static const std::vector<RequestField> fields = declare();
    return fields;
}

const RequestField& requestField(std::string_view path)
{
    for (const RequestField& f : requestFields())
        if (f.path == path) return f;
    throw std::out_of_range("no request field named '" + std::string(path) + "'");
}

std::string describeRange(const RequestField& f)
{
    if (f.type == FieldType::Choice) return orList(f.choices);
    if (!f.isNumeric()) return fieldTypeName(f.type);
    std::string s = num(f.min) + ".." + num(f.max);
    if (!f.unit.empty()) s += " " + f.unit;
    if (f.type == FieldType::Integer) s += " (whole numbers)";
    if (f.special) s += ", or " + num(*f.special) + " (" + f.specialMeaning + ")";
    return s;
}

bool inRange(const RequestField& f, double v)
{
    if (!std::isfinite(v)) return false;
    if (f.special && v == *f.special) return true;
    if (f.type == FieldType::Integer && v != std::floor(v)) return false;
    return v >= f.min && v <= f.max;
}

namespace {

template <class Pred> std::string keyOf(const SnapshotRequest& r, Pred take)
{
    std::string key;
    for (const RequestField& f : requestFields()) {
        if (!take(f)) continue;
        key += f.path;
        key += '=';
        key += f.toJson(r).dump();
        key += ';';
    }
    return key;
}

} // namespace

std::string stageKey(const SnapshotRequest& r, Stage s)
{
    const bool correlated = r.correlation == Correlation::Correlated;
    return keyOf(r, [&](const RequestField& f) {
        if (f.stage > s || f.stage >= Stage::Display) return false;
        return f.stage != Stage::TerrainMesh || correlated || s == Stage::TerrainMesh;
    });
}

std::string fieldsKey(const SnapshotRequest& r, std::string_view prefix)
{
    return keyOf(r, [&](const RequestField& f) { return f.path.starts_with(prefix); });
}

Json fieldsJson()
{
    const SnapshotRequest defaults;
    Json all = Json::array();
    for (const RequestField& f : requestFields()) {
        Json j = {{"path", f.path}, {"type", fieldTypeName(f.type)}, {"stage", stageName(f.stage)}, {"description", f.description}};
        const Json d = f.toJson(defaults);
        j["default"] = d;
        if (f.isNumeric()) {
            j["min"] = f.min;
            j["max"] = f.max;
            if (f.special) j["special"] = {{"value", *f.special}, {"meaning", f.specialMeaning}};
        }
        if (f.type == FieldType::Choice) j["choices"] = f.choices;
        if (!f.unit.empty()) j["unit"] = f.unit;
        j["allowed"] = describeRange(f);
        all.push_back(j);
    }
    return all;
}

} // namespace sarsnap::core
