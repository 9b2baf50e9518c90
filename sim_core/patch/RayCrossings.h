#pragma once
// The radar's rays where they cross one row line of the patch: each ray's depression tangent at
// the surface there, and the join into its horizon. These are the wavefront sweep's inner loops
// (patch/WavefrontSweep.cpp): two samples a ray a row, 2 N^2 in a snapshot. Each ray needs the
// row at its own column, which is a gather, and gathers are slow on this machine (an AMD EPYC
// with AVX-512). The rays are evenly spaced in slope, and neighbouring rays cross a row a pixel
// or less apart, so eight rays' columns fall inside 16 consecutive pixels. The AVX-512 version
// loads those 16 pixels once and permutes them into place. Eight rays whose columns are spread
// wider (at the clamped ends) are read pixel by pixel. The arithmetic is the plain loops'
// arithmetic, operation for operation: `exact` holds those loops, as the definition, and the
// build's version gives the same bits (test_shadow_sweeps checks this on random lines).

namespace sarsnap::core {

/// The rays on one line y: ray k crosses it at column uo + slope[k] dy (pixel centres at integer
/// columns). Its depression tangent over a surface height h there is
/// (A - h) invDy invLength[k] + curve length[k], where dy is the distance past the radar along y,
/// invDy = 1 / dy, and curve = dy / (2 Re).
struct RayLine {
    const double* slope = nullptr;
    const double* length = nullptr;
    const double* invLength = nullptr;
    double uo = 0, dy = 1, invDy = 1, curve = 0, A = 0;
};

/// T[k] for rays ka..kb - 1: each one's tangent over row `a` (n pixels), linear along the row at
/// its column clamped to 0..n - 1.
void tangentsAlong(const RayLine& line, int ka, int kb, const float* a, int n, double* T);

/// Half-way between rows `a` and `b`, the mean of the two rows' linear values: each ray's tangent
/// there joins its horizon H, and so does its previous tangent T where `join` holds.
void horizonsBetween(const RayLine& line, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H);

/// True when this build has the AVX-512 versions (the build machine's instruction set).
bool rayCrossingsVectorised();

namespace exact {
void tangentsAlong(const RayLine& line, int ka, int kb, const float* a, int n, double* T);
void horizonsBetween(const RayLine& line, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H);
} // namespace exact

} // namespace sarsnap::core
