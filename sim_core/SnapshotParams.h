#pragma once
// Every parameter of a snapshot, grouped by the stage that uses it, with the report's values as
// defaults. The request JSON (SnapshotRequest.h) reads and writes exactly these fields.
#include <string>
#include <vector>

namespace sarsnap::core {

/// The default TLU (sqrt over 33 entries).
std::vector<double> defaultTlu();

/// How intrapatch sweeps run. Parallel: the report's columns; radial: along rays from the radar.
enum class SweepKind { Parallel, Radial };

struct PlanViewParams {
    int supersample = 1;        ///< plan view computed at grid x supersample, then area-averaged
    bool texture = true;        ///< SAR-only texture modulation per material (world-anchored)
};

struct ShadowParams {
    /// Intervening-terrain rays across the patch's near edge; the report used 9. 0 = one ray per
    /// column.
    int rays = 9;
    /// Intrapatch terrain: the report's nearest-post grid of this many samples a side, expanded
    /// by bilinear interpolation (32); 0 = the DEM's full resolution, bilinear at every pixel.
    int intrapatchGrid = 32;
    bool curvature = true;      ///< earth curvature with refraction (false: the report's flat earth)
    double kFactor = 4.0 / 3.0; ///< effective earth radius factor (4/3 for radar)
    /// Distance used in the parallel sweep's tangent: the report's range-only distance Dp
    /// (true) or the true ground distance from the radar to each pixel (false).
    bool reportDistance = true;
    SweepKind sweep = SweepKind::Parallel;
    /// Samples per DEM post spacing along intervening rays (1 = the report's spacing); radial
    /// sweeps also step this much finer than half a pixel inside the patch.
    double raySamplesPerPost = 1.0;
    /// Low-pass kernel applied to the shadow mask before merging (rows x cols, row-major).
    int smoothRows = 3, smoothCols = 3;
    std::vector<double> smoothKernel = std::vector<double>(9, 1.0 / 9.0);
};

struct IncidenceParams {
    double k1 = 0.3;            ///< ambient illumination
    double k2 = 1.0;            ///< multiplicative illumination
    /// TLU: values at equally spaced inputs over [0, 1] (linear in between; inputs clamped to
    /// [0, 1]). The default, sqrt, accentuates small angles (low grazing).
    std::vector<double> tlu = defaultTlu();
    /// Collimated illumination (the same radar direction for every pixel, from the patch
    /// centre): for comparison with gdaldem hillshade.
    bool collimated = false;
};

struct BrighteningParams {
    bool enabled = true;
    double stepM = 2.0;         ///< a feature-height rise of at least this much is a leading edge
    int pixels = 2;             ///< pixels brightened beyond each edge (away from the radar)
    int shift = 1;              ///< multiplied by 2^shift, limited to 255
};

struct FarShoreParams {
    bool enabled = true;
    int waterThreshold = 3;     ///< pre-shadow reflectivity 0..threshold is water (report: 0..3)
    int pixels = 3;             ///< land pixels behind a water-to-land transition
    int shift = 1;              ///< multiplied by 2^shift, limited to 255
};

struct BlurParams {
    double narrowBelowDeg = 15.0; ///< squint below this: the large kernel (report: 15)
    double noneAboveDeg = 60.0;   ///< squint above this: no blur (report: 60)
    int largeRows = 4, largeCols = 8;  ///< report: 4 rows x 8 columns
    std::vector<double> largeKernel = std::vector<double>(32, 1.0 / 32.0);
    int smallRows = 1, smallCols = 4;  ///< report: 1 row x 4 columns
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
    double slope = 1.0;         ///< output grey levels per input level
    double intercept = 0.0;     ///< input level mapped to 0 (the moving x-intercept)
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
/// Sets the accuracy knobs of `p` to the preset's values.
void applyFidelity(Fidelity f, SnapshotParams& p);
/// The report's effect parameters with the preset's accuracy knobs.
SnapshotParams paramsFor(Fidelity f);

} // namespace sarsnap::core
