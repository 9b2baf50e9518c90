#pragma once
// "Exact every so many samples, linear in between": the rays' sample positions go through a
// smooth map (patch frame -> WGS84 -> DEM posts, through PROJ for a projected DEM) that is
// computed exactly at a few knots and interpolated between them.
#include <algorithm>
#include <vector>

namespace sarsnap::core {

/// Knot indices 0, every, 2 every, ..., and n - 1 (n >= 1).
inline std::vector<int> knotIndices(int n, int every)
{
    std::vector<int> k;
    for (int i = 0; i < n; i += every) k.push_back(i);
    if (k.back() != n - 1) k.push_back(n - 1);
    return k;
}

/// out[knots[j]] = exact[j], and linear in between: out[i] = lerp(exact[j], exact[j + 1], f) with
/// f = (i - knots[j]) / (knots[j + 1] - knots[j]).
template <typename T, typename Lerp> void fillBetweenKnots(const std::vector<int>& knots, const std::vector<T>& exact, T* out, Lerp&& lerp)
{
    for (std::size_t j = 0; j < knots.size(); ++j) out[knots[j]] = exact[j];
    for (std::size_t j = 0; j + 1 < knots.size(); ++j) {
        const int a = knots[j], b = knots[j + 1];
        for (int i = a + 1; i < b; ++i) out[i] = lerp(exact[j], exact[j + 1], static_cast<double>(i - a) / (b - a));
    }
}

} // namespace sarsnap::core
