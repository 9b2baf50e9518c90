#pragma once
// Every parameter of a snapshot, grouped by the stage that uses it, with the report's values as
// defaults (the plan-view and shadow groups, which every sensor shares, are in
// patch/PatchParams.h). The request JSON (sar/SnapshotRequest.h) reads and writes exactly these fields.
#include "patch/PatchParams.h"

#include <string>
#include <vector>

namespace sarsnap::core {

/// The default TLU (sqrt over 33 entries).
std::vector<double> defaultTlu();

struct IncidenceParams {
    double k1 = 0.3; ///< ambient illumination
    double k2 = 1.0; ///< multiplicative illumination
    /// TLU: values at equally spaced inputs over [0, 1] (linear in between; inputs clamped to
    /// [0, 1]). The default, sqrt, accentuates small angles (low grazing).
    std::vector<double> tlu = defaultTlu();
    /// Collimated illumination (the same radar direction for every pixel, from the patch
    /// centre): for comparison with gdaldem hillshade.
    bool collimated = false;
};

struct BrighteningParams {
    bool enabled = true;
    double stepM = 2.0; ///< a feature-height rise of at least this much is a leading edge
    int pixels = 2;     ///< pixels brightened beyond each edge (away from the radar)
    int shift = 1;      ///< multiplied by 2^shift, limited to 255
};

/// What far-shore enhancement takes as water. Either (the default): the plan view's water flag
/// or the report's reflectivity test; Flag: only the feature/sea-rule water flag (dark land such
/// as asphalt is not a shore); Reflectivity: only the report's test on the pre-shadow
/// reflectivity (what the 1989 system had: no flag).
enum class WaterSource { Either, Flag, Reflectivity };

struct FarShoreParams {
    bool enabled = true;
    WaterSource waterSource = WaterSource::Either;
    int waterThreshold = 3; ///< pre-shadow reflectivity 0..threshold is water (report: 0..3)
    int pixels = 3;         ///< land pixels behind a water-to-land transition
    int shift = 1;          ///< multiplied by 2^shift, limited to 255
};

struct BlurParams {
    double narrowBelowDeg = 15.0;     ///< squint below this: the large kernel (report: 15)
    double noneAboveDeg = 60.0;       ///< squint above this: no blur (report: 60)
    int largeRows = 4, largeCols = 8; ///< report: 4 rows x 8 columns
    std::vector<double> largeKernel = std::vector<double>(32, 1.0 / 32.0);
    int smallRows = 1, smallCols = 4; ///< report: 1 row x 4 columns
    std::vector<double> smallKernel = std::vector<double>(4, 0.25);
};

struct NoiseParams {
    /// Rayleigh scale parameter sigma in grey levels; < 0 takes the radar mode's sigma.
    double sigma = -1.0;
    /// No noise on pixels whose pre-noise intensity is below this (shadow, water, roads);
    /// < 0 takes the mode's threshold, else 16.
    double threshold = -1.0;
};

struct GainParams {
    double slope = 1.0;     ///< output grey levels per input level
    double intercept = 0.0; ///< input level mapped to 0 (the moving x-intercept)
};

struct SnapshotParams {
    PlanViewParams planView;
    ShadowParams shadow;
    IncidenceParams incidence;
    BrighteningParams brightening;
    FarShoreParams farShore;
    BlurParams blur;
    NoiseParams noise;
    GainParams gain;
};

/// Named presets of the accuracy knobs (shadow rays, intrapatch resolution, curvature, sweep
/// kind, plan-view supersampling); see README "Fidelity".
enum class Fidelity { Report1989, Fast, Default, Reference };
Fidelity parseFidelity(const std::string& name); ///< throws InputError naming the value
std::string fidelityName(Fidelity f);
/// "either", "flag", "reflectivity" (the request JSON's params.farShore.waterSource).
std::string waterSourceName(WaterSource s);
/// False (v unchanged) for any other name.
bool parseWaterSource(const std::string& name, WaterSource& v);
/// Sets the accuracy knobs of `p` to the preset's values.
void applyFidelity(Fidelity f, SnapshotParams& p);
/// The report's effect parameters with the preset's accuracy knobs.
SnapshotParams paramsFor(Fidelity f);

} // namespace sarsnap::core
