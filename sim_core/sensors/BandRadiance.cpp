#include "sensors/BandRadiance.h"

#include <algorithm>
#include <cmath>

namespace sarsnap::core {

namespace {
constexpr double kH = 6.62607015e-34, kC = 299792458.0, kK = 1.380649e-23;

/// Radiance from wavenumber sigma (1/m) to infinity, W/(m^2 sr).
double fromWavenumber(double sigmaPerM, double tempK)
{
    const double x = kH * kC * sigmaPerM / (kK * tempK);
    const double c = 2 * std::pow(kK * tempK, 4) / (kH * kH * kH * kC * kC);
    double sum = 0;
    for (int n = 1; n <= 2000; ++n) {
        const double dn = n;
        const double term = std::exp(-dn * x) * (x * x * x / dn + 3 * x * x / (dn * dn) + 6 * x / (dn * dn * dn) + 6 / (dn * dn * dn * dn));
        sum += term;
        if (term < 1e-16 * sum) break;
    }
    return c * sum;
}
} // namespace

double planckSpectralRadiance(double lambdaUm, double tempK)
{
    const double l = lambdaUm * 1e-6;
    return 2 * kH * kC * kC / std::pow(l, 5) / std::expm1(kH * kC / (l * kK * tempK)) * 1e-6;
}

double planckBandRadiance(double tempK, double fromUm, double toUm)
{
    return fromWavenumber(1.0 / (toUm * 1e-6), tempK) - fromWavenumber(1.0 / (fromUm * 1e-6), tempK);
}

BandRadianceTable::BandRadianceTable(IrBand band) : band_(band)
{
    double a = 0, b = 0;
    bandLimitsUm(band, a, b);
    const int n = static_cast<int>(std::lround((kTmaxK - kTminK) / kStepK)) + 1;
    table_.resize(n);
    for (int i = 0; i < n; ++i) table_[i] = planckBandRadiance(kTminK + i * kStepK, a, b);
}

} // namespace sarsnap::core
