#include "sensors/ThermalTables.h"

#include <opencv2/core.hpp>

#include <chrono>
#include <cmath>
#include <mutex>

namespace sarsnap::core {

SurfaceClass OrientationClasses::surface(int id, bool sunlit)
{
    if (id == 0) return {0, 0, sunlit};
    const int s = 1 + (id - 1) / kAspects, a = (id - 1) % kAspects;
    return {s * kSlopeStepDeg, a * 360.0 / kAspects, sunlit};
}

ThermalTables ThermalTables::build(const std::vector<ThermalMaterial>& materials, const DayForcing& f, const ColumnParams& p)
{
    const auto t0 = std::chrono::steady_clock::now();
    ThermalTables t;
    t.materials_ = static_cast<int>(materials.size());
    t.steps_ = static_cast<int>(f.steps.size());
    t.stepS = f.stepS;
    const int cols = t.materials_ * OrientationClasses::kCount * 2;
    t.temps_.assign(static_cast<std::size_t>(cols) * t.steps_, 0.f);
    std::vector<double> residual(cols, 0.0);
    cv::parallel_for_(cv::Range(0, cols), [&](const cv::Range& r) {
        for (int k = r.start; k < r.end; ++k) {
            const int m = k / (OrientationClasses::kCount * 2), o = (k / 2) % OrientationClasses::kCount;
            const bool lit = k % 2 == 1;
            float* out = &t.temps_[static_cast<std::size_t>(k) * t.steps_];
            // Water does not depend on orientation (its curve is a closed form, cheap to repeat).
            const ColumnRun run = runColumn(materials[m], OrientationClasses::surface(materials[m].water ? 0 : o, lit), f, p);
            for (int s = 0; s < t.steps_; ++s) out[s] = static_cast<float>(run.surfaceK[s]);
            residual[k] = run.maxResidualWm2;
        }
    });
    t.columns = cols;
    for (double r : residual) t.maxResidualWm2 = std::max(t.maxResidualWm2, r);
    t.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return t;
}

double ThermalTables::at(int m, int o, bool sunlit, double secondsIntoDay) const
{
    const float* row = &temps_[static_cast<std::size_t>((m * OrientationClasses::kCount + o) * 2 + (sunlit ? 1 : 0)) * steps_];
    double x = std::fmod(secondsIntoDay / stepS, static_cast<double>(steps_));
    if (x < 0) x += steps_;
    const int i = static_cast<int>(x) % steps_, j = (i + 1) % steps_;
    const double f = x - std::floor(x);
    return row[i] + f * (row[j] - row[i]);
}

std::vector<float> ThermalTables::slice(double secondsIntoDay) const
{
    std::vector<float> out(static_cast<std::size_t>(materials_) * OrientationClasses::kCount * 2);
    for (int m = 0; m < materials_; ++m)
        for (int o = 0; o < OrientationClasses::kCount; ++o)
            for (int l = 0; l < 2; ++l)
                out[(m * OrientationClasses::kCount + o) * 2 + l] = static_cast<float>(at(m, o, l == 1, secondsIntoDay));
    return out;
}

} // namespace sarsnap::core
