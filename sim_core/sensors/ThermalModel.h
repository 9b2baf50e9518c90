#pragma once
// The IR model's physics: a 1-D surface energy balance per surface class over a layered
// subsurface (docs/models.md "Infrared" has the equations).
//
//   C0 dT0/dt = (1 - a) [Ib cos(i) s + Id Vs + a_g G (1 - Vs)] + eps [Ld Vs + sigma Ta^4 (1 - Vs)]
//               - eps sigma T0^4 + h (Ta - T0) - LE + conduction from below
//   h = 5.7 + 3.8 u;  LE = f max(0, Rn);  Vs = (1 + cos slope) / 2;  s = 1 sunlit, 0 shadowed
//
// The subsurface: `layers` finite-volume layers to `depthM`, thickening geometrically downwards,
// the bottom held at the deep temperature; backward Euler in time (unconditionally stable) with
// Newton iterations on the non-linear surface flux, spun up over `spinUpDays` repeats of the
// day's forcing. Water follows the daily mean air temperature with a small lagged swing;
// materials with maxTempK (snow) are clamped there, the excess energy going to melt.
#include "sensors/Atmosphere.h"
#include "sensors/ThermalMaterials.h"

#include <vector>

namespace sarsnap::core {

/// One surface class: orientation and whether it sees the sun.
struct SurfaceClass {
    double slopeDeg = 0;  ///< 0 horizontal .. 90 vertical
    double aspectDeg = 0; ///< azimuth the slope faces (downhill), degrees true
    bool sunlit = true;   ///< false: no direct sun all day (shadowed)
};

struct ColumnParams {
    int layers = 16;      ///< 10..20
    double depthM = 0.5;  ///< to the held deep temperature
    double stretch = 1.2; ///< each layer this much thicker than the one above
    int spinUpDays = 3;   ///< repeats of the day before the recorded one
    double newtonTolK = 1e-7;
};

/// The surface's energy terms at one step, W/m^2 (positive into the surface).
struct SurfaceFluxes {
    double shortwave = 0, longwaveIn = 0, emitted = 0, convection = 0, latent = 0, conduction = 0, melt = 0;
};

struct ColumnRun {
    std::vector<double> surfaceK; ///< surface temperature at each step of the recorded day
    double stepS = 120;
    /// Largest |energy gained by the column per second - net flux through its top and bottom|
    /// over every step (spin-up included), W/m^2.
    double maxResidualWm2 = 0;
    int newtonIterationsMax = 0;
    std::vector<double> layerTopM;     ///< depth of each layer's top, metres
    std::vector<double> finalProfileK; ///< layer temperatures at the end
    std::vector<SurfaceFluxes> fluxes; ///< per step of the recorded day
};

/// Per-area thermal inertia sqrt(k rho c), J/(m^2 K s^0.5).
double thermalInertia(const ThermalMaterial& m);

/// Runs one surface class through the day's forcing (spin-up, then the recorded day).
ColumnRun runColumn(const ThermalMaterial& m, const SurfaceClass& cls, const DayForcing& f, const ColumnParams& p = {});

} // namespace sarsnap::core
