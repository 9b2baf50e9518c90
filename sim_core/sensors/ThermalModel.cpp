#include "sensors/ThermalModel.h"

#include "base/Units.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

double thermalInertia(const ThermalMaterial& m) { return std::sqrt(m.conductivityWmK * m.heatCapacityJm3K); }

namespace {

/// The surface's radiative and turbulent forcing for a class at one step (everything but the
/// terms that depend on the surface temperature).
struct ClassForcing {
    double absorbedShortwave = 0; ///< W/m^2
    double longwaveIn = 0;        ///< absorbed, W/m^2 (eps times the incoming)
    double airK = 293.15;
};

ClassForcing classForcing(const ThermalMaterial& m, const SurfaceClass& c, const ForcingStep& s)
{
    const double sl = c.slopeDeg * kDegToRad, as = c.aspectDeg * kDegToRad;
    const double nE = std::sin(sl) * std::sin(as), nN = std::sin(sl) * std::cos(as), nU = std::cos(sl);
    const double cosI = std::max(0.0, nE * s.sunE + nN * s.sunN + nU * s.sunU);
    const double sky = 0.5 * (1 + std::cos(sl)); // sky view factor of a tilted plane
    const double direct = c.sunlit && s.sunU > 0 ? s.directNormalWm2 * cosI : 0.0;
    const double reflected = m.albedo * s.globalHorizontalWm2 * (1 - sky); // from the ground around
    ClassForcing f;
    f.absorbedShortwave = (1 - m.albedo) * (direct + s.diffuseHorizontalWm2 * sky + reflected);
    f.longwaveIn = m.emissivity * (s.skyLongwaveWm2 * sky + kStefanBoltzmann * std::pow(s.airK, 4) * (1 - sky));
    f.airK = s.airK;
    return f;
}

/// The net flux into the surface at temperature T (all but conduction), and its derivative.
double surfaceFlux(const ThermalMaterial& m, const ClassForcing& f, double hConv, double T, double& dFdT, SurfaceFluxes* out)
{
    const double emitted = m.emissivity * kStefanBoltzmann * T * T * T * T;
    const double rn = f.absorbedShortwave + f.longwaveIn - emitted;
    double le = 0, dle = 0;
    if (rn > 0 && m.evaporativeFraction > 0) {
        le = m.evaporativeFraction * rn;
        dle = -m.evaporativeFraction * 4 * m.emissivity * kStefanBoltzmann * T * T * T;
    }
    const double conv = hConv * (f.airK - T);
    dFdT = -4 * m.emissivity * kStefanBoltzmann * T * T * T - hConv - dle;
    if (out) *out = {f.absorbedShortwave, f.longwaveIn, -emitted, conv, -le, 0, 0};
    return rn + conv - le;
}

} // namespace

ColumnRun runColumn(const ThermalMaterial& m, const SurfaceClass& cls, const DayForcing& f, const ColumnParams& p)
{
    ColumnRun run;
    run.stepS = f.stepS;
    const int steps = static_cast<int>(f.steps.size());
    run.surfaceK.resize(steps);
    if (m.water) {
        // Water: mixed and of high inertia, it stays near the daily mean air temperature with a
        // small swing lagging the air's.
        for (int i = 0; i < steps; ++i)
            run.surfaceK[i] = f.meanAirK + m.waterSwingK * std::cos(2 * kPi * (f.steps[i].solarHour - 15.0 - m.waterLagH) / 24.0);
        return run;
    }
    const int N = std::clamp(p.layers, 2, 64);
    std::vector<double> dz(N), C(N), K(N), T(N, f.deepK), a(N), b(N), c(N), d(N), cp(N), dp(N), Tn(N);
    const double dz0 = p.stretch == 1.0 ? p.depthM / N : p.depthM * (p.stretch - 1) / (std::pow(p.stretch, N) - 1);
    run.layerTopM.resize(N);
    double top = 0;
    for (int i = 0; i < N; ++i) {
        dz[i] = dz0 * std::pow(p.stretch, i);
        run.layerTopM[i] = top;
        top += dz[i];
        C[i] = m.heatCapacityJm3K * dz[i];
    }
    // K[i]: conductance between layer i and i + 1 (the last: to the deep boundary).
    for (int i = 0; i < N - 1; ++i) K[i] = m.conductivityWmK / (0.5 * (dz[i] + dz[i + 1]));
    K[N - 1] = m.conductivityWmK / (0.5 * dz[N - 1]);
    const double h = 5.7 + 3.8 * f.windMs;
    const double dt = f.stepS;
    const int days = std::max(0, p.spinUpDays) + 1;
    if (!run.fluxes.capacity()) run.fluxes.reserve(steps);
    for (int day = 0; day < days; ++day) {
        const bool record = day == days - 1;
        for (int s = 0; s < steps; ++s) {
            const ClassForcing cf = classForcing(m, cls, f.steps[s]);
            double Ts = T[0];
            bool clamped = false;
            int it = 0;
            for (; it < 30; ++it) {
                double dF = 0;
                const double F = surfaceFlux(m, cf, h, Ts, dF, nullptr);
                for (int i = 0; i < N; ++i) {
                    const double kUp = i > 0 ? K[i - 1] : 0.0;
                    a[i] = -kUp;
                    c[i] = i < N - 1 ? -K[i] : 0.0;
                    b[i] = C[i] / dt + kUp + K[i];
                    d[i] = C[i] / dt * T[i];
                }
                d[N - 1] += K[N - 1] * f.deepK;
                if (clamped) { // the surface held at its maximum: a fixed value
                    b[0] = 1;
                    c[0] = 0;
                    d[0] = m.maxTempK;
                } else {
                    b[0] -= dF;
                    d[0] += F - dF * Ts;
                }
                // Thomas algorithm.
                cp[0] = c[0] / b[0];
                dp[0] = d[0] / b[0];
                for (int i = 1; i < N; ++i) {
                    const double den = b[i] - a[i] * cp[i - 1];
                    cp[i] = c[i] / den;
                    dp[i] = (d[i] - a[i] * dp[i - 1]) / den;
                }
                Tn[N - 1] = dp[N - 1];
                for (int i = N - 2; i >= 0; --i) Tn[i] = dp[i] - cp[i] * Tn[i + 1];
                const double change = std::abs(Tn[0] - Ts);
                Ts = Tn[0];
                if (!clamped && Ts > m.maxTempK) {
                    clamped = true;
                    Ts = m.maxTempK;
                    continue;
                }
                if (change < p.newtonTolK || clamped) break;
            }
            run.newtonIterationsMax = std::max(run.newtonIterationsMax, it + 1);
            // Energy balance of the whole column over the step.
            double dF = 0;
            SurfaceFluxes fl;
            const double F = surfaceFlux(m, cf, h, Tn[0], dF, &fl);
            double gained = 0;
            for (int i = 0; i < N; ++i) gained += C[i] * (Tn[i] - T[i]);
            const double bottom = K[N - 1] * (f.deepK - Tn[N - 1]);
            // Clamped: what the surface takes beyond warming its layer goes to melt.
            const double melt = clamped ? F + K[0] * (Tn[1] - Tn[0]) - C[0] * (Tn[0] - T[0]) / dt : 0.0;
            const double residual = gained / dt - (F - melt + bottom);
            run.maxResidualWm2 = std::max(run.maxResidualWm2, std::abs(residual));
            fl.conduction = K[0] * (Tn[1] - Tn[0]);
            fl.melt = -melt;
            T = Tn;
            if (record) {
                run.surfaceK[s] = T[0];
                run.fluxes.push_back(fl);
            }
        }
    }
    run.finalProfileK = T;
    return run;
}

} // namespace sarsnap::core
