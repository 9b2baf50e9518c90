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

    void value(const RequestField& f, double v)
    {
        // The request's own limits, not the defaults, bound its grid and scale.
        if (f.path == "patch.grid" || f.path == "patch.scaleNmi") {
            RequestField own = f;
            own.min = f.path == "patch.grid" ? limits_.minGrid : limits_.minScaleNmi;
            own.max = f.path == "patch.grid" ? limits_.maxGrid : limits_.maxScaleNmi;
            if (!inRange(own, v)) fail(f.path, num(v) + " is not allowed: must be " + describeRange(own));
        } else if (!inRange(f, v)) {
            fail(f.path, num(v) + " is not allowed: must be " + describeRange(f));
        }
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
        if (!(sum > 1e-9)) fail(field, "weights sum to " + num(sum) + "; a low-pass kernel needs a positive sum (it is normalised to 1)");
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

std::vector<std::string> requestProblems(const SnapshotRequest& r, const RadarModeTable* modes)
{
    Checker c(r.limits);
    const PatchRequest& p = r.patch;
    const SnapshotParams& q = r.params;
    // Every numeric and choice field against its declared range (sar/RequestFields.cpp): the
    // geometry's first, since the range to the patch needs them valid.
    auto checkFields = [&](bool geometry) {
        for (const RequestField& f : requestFields())
            if ((f.isNumeric() || f.type == FieldType::Choice) && (f.stage == Stage::Geometry) == geometry) c.value(f, f.number(r));
    };
    checkFields(true);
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
    const RequestField& sr = requestField("params.noise.sigma");
    const RequestField& tr = requestField("params.noise.threshold");
    for (const auto& [name, v] : r.radarModes) {
        if (!(v.sigma >= sr.min && v.sigma <= sr.max))
            c.fail("radarModes." + name + ".sigma",
                   num(v.sigma) + " is not allowed: must be " + num(sr.min) + ".." + num(sr.max) + " " + sr.unit);
        if (!(v.threshold < 0 || (v.threshold >= tr.min && v.threshold <= tr.max)) || std::isnan(v.threshold))
            c.fail("radarModes." + name + ".threshold", num(v.threshold) + " is not allowed: must be " + num(tr.min) + ".." + num(tr.max) +
                                                            " " + tr.unit + ", or -1 for the default");
    }

    checkFields(false);
    // The plan view is rendered at grid x supersample a side: cap it at the largest grid.
    if (inRange(requestField("params.planView.supersample"), q.planView.supersample) && p.grid > 0 &&
        static_cast<long long>(p.grid) * q.planView.supersample > 2LL * GeometryLimits{}.maxGrid)
        c.fail("params.planView.supersample", std::to_string(q.planView.supersample) + " at grid " + std::to_string(p.grid) + " renders " +
                                                  std::to_string(static_cast<long long>(p.grid) * q.planView.supersample) +
                                                  " pixels a side; at most " + std::to_string(2 * GeometryLimits{}.maxGrid));
    const ShadowParams& s = q.shadow;
    if (s.intrapatchGrid > p.grid && p.grid > 0)
        c.fail("params.shadow.intrapatchGrid", std::to_string(s.intrapatchGrid) + " is finer than the grid (" + std::to_string(p.grid) +
                                                   " px); use at most the grid, or 0 for the DEM");
    c.kernel("params.shadow.smoothKernel", s.smoothRows, s.smoothCols, s.smoothKernel);

    c.tlu(q.incidence.tlu);

    const BlurParams& b = q.blur;
    if (b.narrowBelowDeg > b.noneAboveDeg)
        c.fail("params.blur", "narrowBelowDeg (" + num(b.narrowBelowDeg) + ") must not exceed noneAboveDeg (" + num(b.noneAboveDeg) + ")");
    // Both kernels are checked whatever the squint: a request must not be valid only because the
    // stage that would read its bad kernel happens to be skipped at this geometry.
    c.kernel("params.blur.largeKernel", b.largeRows, b.largeCols, b.largeKernel);
    c.kernel("params.blur.smallKernel", b.smallRows, b.smallCols, b.smallKernel);

    const Environment& e = r.environment;
    for (const auto& [name, m] : e.thermal) {
        if (name.empty() || name.size() > 100)
            c.fail("environment.thermal", "'" + name.substr(0, 40) + "': a material name must have 1..100 characters");
        for (const std::string& p : thermalMaterialProblems(m, "environment.thermal." + name))
            c.problems.push_back(describe("request", "", p));
    }
    try {
        parseIsoTime(e.time, std::isfinite(p.center.lonDeg) ? p.center.lonDeg : 0.0, "environment.time");
    } catch (const InputError& err) {
        c.problems.push_back(err.what());
    }
    if (!r.sensors.sar && !r.sensors.visual && !r.sensors.ir) c.fail("sensors", "is empty: give at least one of sar, visual, ir");
    // The preset's name is a label shown in lists and file summaries: one printable line.
    if (r.preset.size() > 200 ||
        std::any_of(r.preset.begin(), r.preset.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; }))
        c.fail("preset", "'" + r.preset.substr(0, 40) + (r.preset.size() > 40 ? "...'" : "'") +
                             " is not allowed: a preset name is one line of at most 200 characters");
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
        s << "the ownship at " << own.altFt << " ft (" << altM << " m) MSL is below the terrain at its position (" << e.elevationM << " m)";
        throw InputError(describe("request", "ownship.altFt", s.str()));
    }
}

} // namespace sarsnap::core
