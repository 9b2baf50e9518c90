#pragma once
// The IR server's cache (as VRSG's): for every material in the patch, every orientation class
// (slope 0, 15, 30, 45, 60 degrees; 8 aspects) and sunlit or shadowed, the surface temperature
// over the local solar day from the thermal model, so that a snapshot at any time of that day is
// a table look-up per pixel. Built in parallel; rebuilt only when the day, the place (to 0.1
// degree) or the weather changes.
#include "sensors/ThermalModel.h"

#include <vector>

namespace sarsnap::core {

struct OrientationClasses {
    static constexpr int kSlopes = 5; ///< 0, 15, 30, 45, 60 degrees
    static constexpr double kSlopeStepDeg = 15;
    static constexpr int kAspects = 8; ///< 0, 45, .. 315 degrees
    static constexpr int kCount = 1 + (kSlopes - 1) * kAspects;
    /// Class id of slope class s (0..4) and aspect class a (0..7); slope 0 has one class.
    static int id(int s, int a) { return s == 0 ? 0 : 1 + (s - 1) * kAspects + ((a % kAspects) + kAspects) % kAspects; }
    static SurfaceClass surface(int id, bool sunlit);
};

class ThermalTables {
public:
    ThermalTables() = default;
    /// Runs every (material, orientation, sunlit/shadowed) column through `f`.
    static ThermalTables build(const std::vector<ThermalMaterial>& materials, const DayForcing& f, const ColumnParams& p = {});

    int materials() const { return materials_; }
    /// Surface temperature, kelvin, at `secondsIntoDay` after the day's start (periodic, linear
    /// between steps), for material slot m, orientation class o.
    double at(int m, int o, bool sunlit, double secondsIntoDay) const;
    /// Every (m, o, sunlit) at one time: index (m * kCount + o) * 2 + sunlit.
    std::vector<float> slice(double secondsIntoDay) const;

    double buildMs = 0;
    int columns = 0;
    double maxResidualWm2 = 0;
    double stepS = 120;

private:
    int materials_ = 0, steps_ = 0;
    std::vector<float> temps_; ///< [(m * kCount + o) * 2 + lit][step]
};

} // namespace sarsnap::core
