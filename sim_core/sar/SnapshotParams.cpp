#include "sar/SnapshotParams.h"

#include "base/Error.h"

#include <cmath>

namespace sarsnap::core {

std::vector<double> defaultTlu()
{
    std::vector<double> t(33);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = std::sqrt(static_cast<double>(i) / (t.size() - 1));
    return t;
}

Fidelity parseFidelity(const std::string& name)
{
    if (name == "report1989") return Fidelity::Report1989;
    if (name == "fast") return Fidelity::Fast;
    if (name == "default") return Fidelity::Default;
    if (name == "reference") return Fidelity::Reference;
    throw InputError(describe("request", "fidelity", "unknown fidelity '" + name + "' (report1989, fast, default, reference)"));
}

std::string fidelityName(Fidelity f)
{
    switch (f) {
    case Fidelity::Report1989: return "report1989";
    case Fidelity::Fast: return "fast";
    case Fidelity::Default: return "default";
    case Fidelity::Reference: return "reference";
    }
    return "default";
}

std::string waterSourceName(WaterSource s)
{
    switch (s) {
    case WaterSource::Flag: return "flag";
    case WaterSource::Reflectivity: return "reflectivity";
    case WaterSource::Either: break;
    }
    return "either";
}

bool parseWaterSource(const std::string& name, WaterSource& v)
{
    for (WaterSource s : {WaterSource::Either, WaterSource::Flag, WaterSource::Reflectivity})
        if (name == waterSourceName(s)) {
            v = s;
            return true;
        }
    return false;
}

void applyFidelity(Fidelity f, SnapshotParams& p)
{
    ShadowParams& s = p.shadow;
    switch (f) {
    case Fidelity::Report1989: // the report: 9 rays, 32x32 intrapatch grid, flat earth, range-only distance
        s.rays = 9;
        s.intrapatchGrid = 32;
        s.curvature = false;
        s.reportDistance = true;
        s.sweep = SweepKind::Parallel;
        s.raySamplesPerPost = 1.0;
        p.planView.supersample = 1;
        break;
    case Fidelity::Fast: // report-like sampling, but the earth is curved and distances are true
        s.rays = 33;
        s.intrapatchGrid = 64;
        s.curvature = true;
        s.reportDistance = false;
        s.sweep = SweepKind::Parallel;
        s.raySamplesPerPost = 1.0;
        p.planView.supersample = 1;
        break;
    case Fidelity::Default: // radial rays visited in row order on full-resolution intrapatch terrain, rays at post spacing
        s.rays = 0;
        s.intrapatchGrid = 0;
        s.curvature = true;
        s.reportDistance = false;
        s.sweep = SweepKind::Wavefront;
        s.raySamplesPerPost = 1.0;
        p.planView.supersample = 1;
        break;
    case Fidelity::Reference: // the exact path: radial sweeps, rays at half-post spacing, supersampled plan view
        s.rays = 0;
        s.intrapatchGrid = 0;
        s.curvature = true;
        s.reportDistance = false;
        s.sweep = SweepKind::Radial;
        s.raySamplesPerPost = 2.0;
        p.planView.supersample = 2;
        break;
    }
}

SnapshotParams paramsFor(Fidelity f)
{
    SnapshotParams p;
    applyFidelity(f, p);
    return p;
}

} // namespace sarsnap::core
