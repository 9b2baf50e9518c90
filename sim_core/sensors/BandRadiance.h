#pragma once
// Band radiance: Planck's law integrated over the IR sensor's band (3-5 or 8-12 um), by the
// series of Widger & Woodall (1976, "Integration of the Planck blackbody radiation function",
// Bull. Am. Meteorol. Soc. 57), and a table of it in temperature for per-pixel use.
#include "sensors/Environment.h"

#include <vector>

namespace sarsnap::core {

/// Spectral radiance of a blackbody, W/(m^2 sr um), at wavelength lambdaUm micrometres.
double planckSpectralRadiance(double lambdaUm, double tempK);
/// Blackbody radiance over [fromUm, toUm], W/(m^2 sr) (the Widger-Woodall series).
double planckBandRadiance(double tempK, double fromUm, double toUm);

/// planckBandRadiance tabulated every 0.05 K over 150..450 K, linear between (outside: clamped
/// to the ends); exact to 1e-5 relative in that range.
class BandRadianceTable {
public:
    explicit BandRadianceTable(IrBand band);
    double operator()(double tempK) const
    {
        double x = (tempK - kTminK) / kStepK;
        x = x < 0 ? 0 : (x > table_.size() - 1.0 ? table_.size() - 1.0 : x);
        std::size_t i = static_cast<std::size_t>(x);
        if (i > table_.size() - 2) i = table_.size() - 2;
        return table_[i] + (x - i) * (table_[i + 1] - table_[i]);
    }
    static constexpr double kTminK = 150, kTmaxK = 450, kStepK = 0.05;
    IrBand band() const { return band_; }

private:
    IrBand band_;
    std::vector<double> table_;
};

} // namespace sarsnap::core
