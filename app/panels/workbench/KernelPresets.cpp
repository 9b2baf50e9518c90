#include "KernelPresets.h"

#include <cmath>
#include <numbers>

namespace sarsnap::app {

namespace {

/// Separable Gaussian, rows x cols, sigmas in pixels, sum 1.
void gaussian(int rows, int cols, double sr, double sc, std::vector<double>& w)
{
    w.assign(static_cast<std::size_t>(rows) * cols, 0.0);
    double sum = 0;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            const double y = r - (rows - 1) / 2.0, x = c - (cols - 1) / 2.0;
            const double v = std::exp(-0.5 * (y * y / (sr * sr) + x * x / (sc * sc)));
            w[static_cast<std::size_t>(r) * cols + c] = v;
            sum += v;
        }
    for (double& v : w) v /= sum;
}

} // namespace

std::vector<ui::KernelEditor::Preset> KernelPresets::blur()
{
    using P = ui::KernelEditor::Preset;
    return {
        P{tr("report 1 × 4 (squint 15..60°)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 1;
              c = 4;
              w.assign(4, 0.25);
          }},
        P{tr("report 4 × 8 (squint below 15°)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 4;
              c = 8;
              w.assign(32, 1.0 / 32);
          }},
        P{tr("Gaussian 5 × 9 (σ 1 × 2 px)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 5;
              c = 9;
              gaussian(5, 9, 1.0, 2.0, w);
          }},
        P{tr("Gaussian azimuth 1 × 7 (σ 1.5 px)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 1;
              c = 7;
              gaussian(1, 7, 1, 1.5, w);
          }},
        P{tr("sinc-like azimuth 1 × 9 (Hann-windowed, main lobe 4 px)"),
          [](int& r, int& c, std::vector<double>& w) {
              // An azimuth-compressed point target: sinc(x / 2) under a Hann window, side lobes negative.
              r = 1;
              c = 9;
              w.assign(9, 0.0);
              double sum = 0;
              for (int i = 0; i < 9; ++i) {
                  const double x = (i - 4) / 2.0;
                  // Exact zeros at the sinc's zero crossings (sin(k pi) is 1e-16, not 0).
                  const double sinc =
                      x == 0 ? 1.0 : (std::fmod(x, 1.0) == 0 ? 0.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x));
                  const double hann = 0.5 + 0.5 * std::cos(std::numbers::pi * (i - 4) / 5.0);
                  w[static_cast<std::size_t>(i)] = sinc * hann;
                  sum += w[static_cast<std::size_t>(i)];
              }
              for (double& v : w) v /= sum;
          }},
        P{tr("none (1 × 1)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 1;
              c = 1;
              w = {1.0};
          }},
    };
}

std::vector<ui::KernelEditor::Preset> KernelPresets::shadowSmoothing()
{
    using P = ui::KernelEditor::Preset;
    return {
        P{tr("report 3 × 3 box"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 3;
              c = 3;
              w.assign(9, 1.0 / 9);
          }},
        P{tr("Gaussian 5 × 5 (σ 1 px)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 5;
              c = 5;
              gaussian(5, 5, 1, 1, w);
          }},
        P{tr("none (1 × 1: hard shadow edges)"),
          [](int& r, int& c, std::vector<double>& w) {
              r = 1;
              c = 1;
              w = {1.0};
          }},
    };
}

} // namespace sarsnap::app
