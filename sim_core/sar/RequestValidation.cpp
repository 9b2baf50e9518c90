#include "sar/RequestValidation.h"

#include "base/Error.h"
#include "base/Geo.h"
#include "base/Units.h"
#include "patch/TerrainMesh.h"
#include "sar/RadarModes.h"
#include "scene/Scene.h"
#include "sensors/SolarPosition.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sarsnap::core {

namespace {

// Why these bounds (they are user-facing, keep the reasons next to them):
// - raySamplesPerPost <= 8 and supersample <= 4: beyond them the cost grows without a visible
//   change (1e6 samples per post made a 64 x 64 snapshot run for minutes);
// - kernels up to 9 x 15 (rows x cols), the largest the experimenter's editor offers; weights
//   within +-1000 so that their sum cannot overflow a float image;
// - the TLU 2..1024 entries of 0..4 (a multiplier of the reflectivity), k1 0..4, k2 0..16;
// - sigma up to 255 grey levels (the whole 8-bit range); -1 takes the radar mode's value.
FieldRange range(std::string field, double min, double max, std::string unit, bool integer = false,
                 std::optional<double> special = std::nullopt, std::string meaning = {})
{
    return {std::move(field), min, max, std::move(unit), integer, special, std::move(meaning)};
}

const std::vector<FieldRange> kRanges = {
    range("patch.lat", -90, 90, "deg"),
    range("patch.lon", -180, 180, "deg"),
    range("patch.scaleNmi", GeometryLimits{}.minScaleNmi, GeometryLimits{}.maxScaleNmi, "nmi"),
    range("patch.grid", double(GeometryLimits{}.minGrid), double(GeometryLimits{}.maxGrid), "px", true),
    range("ownship.lat", -90, 90, "deg"),
    range("ownship.lon", -180, 180, "deg"),
    range("ownship.altFt", 1, 100000, "ft"),
    range("ownship.headingDeg", -360, 720, "deg"),
    range("maxRangeNmi", 1, 250, "nmi"),
    range("params.planView.supersample", 1, 4, "", true),
    range("params.shadow.rays", 2, 4096, "", true, 0.0, "one ray per column"),
    range("params.shadow.intrapatchGrid", 2, 4096, "px", true, 0.0, "the DEM at full resolution"),
    range("params.shadow.kFactor", 0.5, 4, ""),
    range("params.shadow.raySamplesPerPost", 0.1, 8, ""),
    range("params.shadow.smoothRows", 1, 9, "", true),
    range("params.shadow.smoothCols", 1, 15, "", true),
    range("params.incidence.k1", 0, 4, ""),
    range("params.incidence.k2", 0, 16, ""),
    range("params.brightening.stepM", 0.01, 1000, "m"),
    range("params.brightening.pixels", 0, 64, "px", true),
    range("params.brightening.shift", 0, 8, "", true),
    range("params.farShore.waterThreshold", 0, 255, "grey levels", true),
    range("params.farShore.pixels", 0, 64, "px", true),
    range("params.farShore.shift", 0, 8, "", true),
    range("params.blur.narrowBelowDeg", 0, 90, "deg"),
    range("params.blur.noneAboveDeg", 0, 90, "deg"),
    range("params.blur.largeRows", 1, 9, "", true),
    range("params.blur.largeCols", 1, 15, "", true),
    range("params.blur.smallRows", 1, 9, "", true),
    range("params.blur.smallCols", 1, 15, "", true),
    range("params.noise.sigma", 0, 255, "grey levels", false, -1.0, "the radar mode's value"),
    range("params.noise.threshold", 0, 255, "grey levels", false, -1.0, "the radar mode's value"),
    range("params.gain.slope", 0.01, 64, ""),
    range("params.gain.intercept", -255, 255, "grey levels"),
    // The environment of the visual and IR sensors: the ranges of weather a training scene has.
    range("environment.airTempC", -60, 60, "degC"),
    range("environment.airSwingK", 0, 30, "K"),
    range("environment.humidityPct", 0, 100, "%"),
    range("environment.windMs", 0, 40, "m/s"),
    range("environment.cloud", 0, 1, ""),
    // The visual database's terrain mesh: at least the two triangles of the square, at most the
    // million the experimenter may ask for (beyond it the mesh build and the frame rate, not the
    // picture, change; the AVTS had 4,000).
    range("polygons", 2, kMaxPolygonBudget, "triangles", true),
};

/// The bounds of a TLU entry and of a kernel weight (not fields of their own in the table).
constexpr double kTluMax = 4.0, kMaxTluEntries = 1024, kMaxKernelWeight = 1000.0;

std::string num(double v)
{
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}

class Checker {
public:
    explicit Checker(const GeometryLimits& limits) : limits_(limits) {}

    void value(const std::string& field, double v)
    {
        FieldRange r = fieldRange(field);
        // The request's own limits, not the defaults, bound its grid and scale.
        if (field == "patch.grid") { r.min = limits_.minGrid; r.max = limits_.maxGrid; }
        if (field == "patch.scaleNmi") { r.min = limits_.minScaleNmi; r.max = limits_.maxScaleNmi; }
        if (!inRange(r, v)) fail(field, num(v) + " is not allowed: must be " + describeRange(r));
    }

    void kernel(const std::string& field, int rows, int cols, const std::vector<double>& k)
    {
        if (rows < 1 || cols < 1) return; // the sizes are reported by value()
        if (static_cast<long long>(k.size()) != static_cast<long long>(rows) * cols) {
            fail(field, "needs rows x cols = " + std::to_string(rows) + " x " + std::to_string(cols) + " = " +
                            std::to_string(static_cast<long long>(rows) * cols) + " weights, got " + std::to_string(k.size()));
            return;
        }
        double sum = 0;
        for (std::size_t i = 0; i < k.size(); ++i) {
            if (!std::isfinite(k[i]) || std::abs(k[i]) > kMaxKernelWeight) {
                fail(field + "[" + std::to_string(i) + "]",
                     num(k[i]) + " is not allowed: weights must be finite, -" + num(kMaxKernelWeight) + ".." + num(kMaxKernelWeight));
                return;
            }
            sum += k[i];
        }
        if (!(sum > 1e-9))
            fail(field, "weights sum to " + num(sum) + "; a low-pass kernel needs a positive sum (it is normalised to 1)");
    }

    void tlu(const std::vector<double>& t)
    {
        const std::string field = "params.incidence.tlu";
        if (t.size() < 2 || t.size() > kMaxTluEntries) {
            fail(field, "has " + std::to_string(t.size()) + " entries; a TLU needs 2.." + num(kMaxTluEntries) +
                            " (values at equally spaced inputs over 0..1)");
            return;
        }
        for (std::size_t i = 0; i < t.size(); ++i)
            if (!std::isfinite(t[i]) || t[i] < 0 || t[i] > kTluMax) {
                fail(field + "[" + std::to_string(i) + "]", num(t[i]) + " is not allowed: entries must be 0.." + num(kTluMax));
                return;
            }
    }

    void fail(const std::string& field, const std::string& what) { problems.push_back(describe("request", field, what)); }

    std::vector<std::string> problems;

private:
    const GeometryLimits& limits_;
};

} // namespace

const std::vector<FieldRange>& requestFieldRanges() { return kRanges; }

const FieldRange& fieldRange(std::string_view field)
{
    for (const FieldRange& r : kRanges)
        if (r.field == field) return r;
    throw std::out_of_range("no request field named '" + std::string(field) + "'");
}

std::string describeRange(const FieldRange& r)
{
    std::string s = num(r.min) + ".." + num(r.max);
    if (!r.unit.empty()) s += " " + r.unit;
    if (r.integer) s += " (whole numbers)";
    if (r.special) s += ", or " + num(*r.special) + " (" + r.specialMeaning + ")";
    return s;
}

bool inRange(const FieldRange& r, double v)
{
    if (!std::isfinite(v)) return false;
    if (r.special && v == *r.special) return true;
    if (r.integer && v != std::floor(v)) return false;
    return v >= r.min && v <= r.max;
}

std::vector<std::string> requestProblems(const SnapshotRequest& r, const RadarModeTable* modes)
{
    Checker c(r.limits);
    const PatchRequest& p = r.patch;
    const SnapshotParams& q = r.params;
    c.value("maxRangeNmi", r.limits.maxRangeNmi);
    c.value("patch.lat", p.center.latDeg);
    c.value("patch.lon", p.center.lonDeg);
    c.value("patch.scaleNmi", p.scaleNmi);
    c.value("patch.grid", p.grid);
    c.value("ownship.lat", p.ownship.position.latDeg);
    c.value("ownship.lon", p.ownship.position.lonDeg);
    c.value("ownship.altFt", p.ownship.altFt);
    c.value("ownship.headingDeg", p.ownship.headingDeg);
    if (c.problems.empty()) {
        // The radar's range limit (the report's 40 nmi), with a millimetre of slack for a patch
        // placed exactly at the limit.
        const double rangeM = geodesicInverse(p.ownship.position, p.center).distanceM;
        if (rangeM > nmiToM(r.limits.maxRangeNmi) + 1e-3)
            c.fail("range", "the patch centre is " + num(std::round(mToNmi(rangeM) * 1000) / 1000) +
                                " nmi from the ownship; the limit is " + num(r.limits.maxRangeNmi) + " nmi");
    }
    if (modes) {
        try {
            modeOf(*modes, r); // the mode exists, and every radarModes entry names one
        } catch (const InputError& e) {
            c.problems.push_back(e.what());
        }
    }
    // The table's values a request carries: as the file's (sigma >= 0, threshold < 0 for the
    // default) within the noise fields' ranges.
    const FieldRange& sr = fieldRange("params.noise.sigma");
    const FieldRange& tr = fieldRange("params.noise.threshold");
    for (const auto& [name, v] : r.radarModes) {
        if (!(v.sigma >= sr.min && v.sigma <= sr.max))
            c.fail("radarModes." + name + ".sigma", num(v.sigma) + " is not allowed: must be " + num(sr.min) + ".." + num(sr.max) + " " + sr.unit);
        if (!(v.threshold < 0 || (v.threshold >= tr.min && v.threshold <= tr.max)) || std::isnan(v.threshold))
            c.fail("radarModes." + name + ".threshold", num(v.threshold) + " is not allowed: must be " + num(tr.min) + ".." + num(tr.max) + " " +
                                                             tr.unit + ", or -1 for the default");
    }

    c.value("params.planView.supersample", q.planView.supersample);
    // The plan view is rendered at grid x supersample a side: cap it at the largest grid.
    if (inRange(fieldRange("params.planView.supersample"), q.planView.supersample) && p.grid > 0 &&
        static_cast<long long>(p.grid) * q.planView.supersample > 2LL * GeometryLimits{}.maxGrid)
        c.fail("params.planView.supersample", std::to_string(q.planView.supersample) + " at grid " + std::to_string(p.grid) +
                                                  " renders " + std::to_string(static_cast<long long>(p.grid) * q.planView.supersample) +
                                                  " pixels a side; at most " + std::to_string(2 * GeometryLimits{}.maxGrid));
    const ShadowParams& s = q.shadow;
    c.value("params.shadow.rays", s.rays);
    c.value("params.shadow.intrapatchGrid", s.intrapatchGrid);
    if (s.intrapatchGrid > p.grid && p.grid > 0)
        c.fail("params.shadow.intrapatchGrid", std::to_string(s.intrapatchGrid) + " is finer than the grid (" +
                                                   std::to_string(p.grid) + " px); use at most the grid, or 0 for the DEM");
    c.value("params.shadow.kFactor", s.kFactor);
    c.value("params.shadow.raySamplesPerPost", s.raySamplesPerPost);
    c.value("params.shadow.smoothRows", s.smoothRows);
    c.value("params.shadow.smoothCols", s.smoothCols);
    c.kernel("params.shadow.smoothKernel", s.smoothRows, s.smoothCols, s.smoothKernel);

    c.value("params.incidence.k1", q.incidence.k1);
    c.value("params.incidence.k2", q.incidence.k2);
    c.tlu(q.incidence.tlu);
    c.value("params.brightening.stepM", q.brightening.stepM);
    c.value("params.brightening.pixels", q.brightening.pixels);
    c.value("params.brightening.shift", q.brightening.shift);
    c.value("params.farShore.waterThreshold", q.farShore.waterThreshold);
    c.value("params.farShore.pixels", q.farShore.pixels);
    c.value("params.farShore.shift", q.farShore.shift);

    const BlurParams& b = q.blur;
    c.value("params.blur.narrowBelowDeg", b.narrowBelowDeg);
    c.value("params.blur.noneAboveDeg", b.noneAboveDeg);
    if (b.narrowBelowDeg > b.noneAboveDeg)
        c.fail("params.blur", "narrowBelowDeg (" + num(b.narrowBelowDeg) + ") must not exceed noneAboveDeg (" +
                                  num(b.noneAboveDeg) + ")");
    // Both kernels are checked whatever the squint: a request must not be valid only because the
    // stage that would read its bad kernel happens to be skipped at this geometry.
    c.value("params.blur.largeRows", b.largeRows);
    c.value("params.blur.largeCols", b.largeCols);
    c.kernel("params.blur.largeKernel", b.largeRows, b.largeCols, b.largeKernel);
    c.value("params.blur.smallRows", b.smallRows);
    c.value("params.blur.smallCols", b.smallCols);
    c.kernel("params.blur.smallKernel", b.smallRows, b.smallCols, b.smallKernel);

    c.value("params.noise.sigma", q.noise.sigma);
    c.value("params.noise.threshold", q.noise.threshold);
    c.value("params.gain.slope", q.gain.slope);
    c.value("params.gain.intercept", q.gain.intercept);
    const Environment& e = r.environment;
    c.value("environment.airTempC", e.airTempC);
    c.value("environment.airSwingK", e.airSwingK);
    c.value("environment.humidityPct", e.humidityPct);
    c.value("environment.windMs", e.windMs);
    c.value("environment.cloud", e.cloud);
    for (const auto& [name, m] : e.thermal) {
        if (name.empty() || name.size() > 100) c.fail("environment.thermal", "'" + name.substr(0, 40) + "': a material name must have 1..100 characters");
        for (const std::string& p : thermalMaterialProblems(m, "environment.thermal." + name)) c.problems.push_back(describe("request", "", p));
    }
    try {
        parseIsoTime(e.time, std::isfinite(p.center.lonDeg) ? p.center.lonDeg : 0.0, "environment.time");
    } catch (const InputError& err) {
        c.problems.push_back(err.what());
    }
    if (!r.sensors.sar && !r.sensors.visual && !r.sensors.ir) c.fail("sensors", "is empty: give at least one of sar, visual, ir");
    c.value("polygons", r.polygons);
    // The preset's name is a label shown in lists and file summaries: one printable line.
    if (r.preset.size() > 200 || std::any_of(r.preset.begin(), r.preset.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; }))
        c.fail("preset", "'" + r.preset.substr(0, 40) + (r.preset.size() > 40 ? "...'" : "'") +
                             " is not allowed: a preset name is one line of at most 200 characters");
    if (r.correlation != Correlation::HighDensity && r.correlation != Correlation::Correlated)
        c.fail("correlation", std::to_string(static_cast<int>(r.correlation)) + " is not allowed: must be 'high-density' or 'correlated'");
    return c.problems;
}

void validateRequest(const SnapshotRequest& r, const RadarModeTable* modes)
{
    const std::vector<std::string> problems = requestProblems(r, modes);
    if (problems.empty()) return;
    std::string all;
    for (const std::string& p : problems) all += (all.empty() ? "" : "\n") + p;
    throw InputError(all);
}

void validateAgainstScene(const PatchRequest& patch, const Scene& scene)
{
    const Ownship& own = patch.ownship;
    const ElevationSample e = scene.elevation(own.position);
    const double altM = ftToM(own.altFt);
    if (e.onDem && altM <= e.elevationM) {
        std::ostringstream s;
        s << "the ownship at " << own.altFt << " ft (" << altM << " m) MSL is below the terrain at its position ("
          << e.elevationM << " m)";
        throw InputError(describe("request", "ownship.altFt", s.str()));
    }
}

} // namespace sarsnap::core
