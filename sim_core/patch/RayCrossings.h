#pragma once
// The radar's rays where they cross one row line of the patch: each ray's depression tangent at
// the surface there, and the join into its horizon. These are the wavefront sweep's inner loops
// (patch/WavefrontSweep.cpp): two samples a ray a row, 2 N^2 in a snapshot. Each ray needs the
// row at its own column, which is a gather, and AVX-512 gathers are slow on some processors
// (AMD EPYC among them). The rays are evenly spaced in slope, and neighbouring rays cross a row a pixel
// or less apart, so eight rays' columns fall inside 16 consecutive pixels. The AVX-512 version
// loads those 16 pixels once and permutes them into place. Eight rays spread wider than that
// (neighbours about two pixels apart or more) are read pixel by pixel. The same holds for the
// judging of a row's pixels by their rays (eight columns' rays in one window of 16 of the band's
// own rays). The arithmetic is the plain loops'
// arithmetic, operation for operation: `exact` holds those loops, as the definition, and the
// version the CPU runs gives the same bits (test_shadow_sweeps checks this on random lines).

#include <cstdint>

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

/// The surface on a row's centre line at column u (pixel centres at integer columns): linear
/// along row `a` (n pixels), u clamped to 0..n - 1. Selects in the order the vector code compares.
inline double heightAlong(const float* a, int n, double u)
{
    const double hi = n - 1.0;
    u = u < 0.0 ? 0.0 : hi < u ? hi : u;
    int i = static_cast<int>(u);
    i = n - 2 < i ? n - 2 : i;
    const double f = u - i;
    return a[i] + f * (a[i + 1] - a[i]);
}

/// Half-way between rows `a` and `b`: the mean of heightAlong on each, the weights found once.
inline double heightBetween(const float* a, const float* b, int n, double u)
{
    const double hi = n - 1.0;
    u = u < 0.0 ? 0.0 : hi < u ? hi : u;
    int i = static_cast<int>(u);
    i = n - 2 < i ? n - 2 : i;
    const double f = u - i;
    return 0.5 * ((a[i] + f * (a[i + 1] - a[i])) + (b[i] + f * (b[i + 1] - b[i])));
}

/// T[k] for rays ka..kb - 1: each one's tangent over row `a` (n pixels), linear along the row at
/// its column clamped to 0..n - 1.
void tangentsAlong(const RayLine& line, int ka, int kb, const float* a, int n, double* T);

/// Half-way between rows `a` and `b`, the mean of the two rows' linear values: each ray's tangent
/// there joins its horizon H, and so does its previous tangent T where `join` holds.
void horizonsBetween(const RayLine& line, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H);

/// The ray of column c on a line: the nearest of kAt0 + c kPerColumn, clamped to 0..kLast ((int)
/// truncates: it differs from floor only on (-1, 0), which the clamp sends to 0 either way).
inline int rayOfColumn(int c, double kAt0, double kPerColumn, int kLast)
{
    const int k = static_cast<int>(kAt0 + c * kPerColumn + 0.5);
    return k < 0 ? 0 : k > kLast ? kLast : k;
}

/// The mask m of columns lo..hi - 1 of a row judged on the row line: column c by the tangent T
/// of its nearest ray (rayOfColumn, clamped to the rays crossing the line, ka..kb) against that
/// ray's horizon H (1 lit, 0 shadow). Returns how many are hidden by something beyond the patch's
/// entry (tangent above the entry horizon E). T, H and E hold kLast + 1 rays. Eight columns'
/// rays span at most 16 neighbours (a column is at most about two rays wide), read as one window
/// like the rows above.
int judgeColumns(int lo, int hi, double kAt0, double kPerColumn, int kLast, int ka, int kb, const double* T, const double* H,
                 const double* E, std::uint8_t* m);

/// True when the AVX-512 versions run (this CPU has AVX-512 F, VL and BW; asked once).
bool rayCrossingsVectorised();

namespace exact {
void tangentsAlong(const RayLine& line, int ka, int kb, const float* a, int n, double* T);
void horizonsBetween(const RayLine& line, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H);
int judgeColumns(int lo, int hi, double kAt0, double kPerColumn, int kLast, int ka, int kb, const double* T, const double* H,
                 const double* E, std::uint8_t* m);
} // namespace exact

} // namespace sarsnap::core
