#pragma once
// Counter-based random numbers: splitmix64's finaliser turns any 64-bit counter into a uniform
// 64-bit value, so a pixel's variate is a pure function of (seed, row, col) and the same bytes
// come out whatever the thread count; and a sequential generator on the same mix for the
// default scene (std distributions are not portable byte for byte). Philox4x32-10 (Salmon et al.
// 2011, the Random123 generator) fills rows: four 32-bit outputs per counter, no state, loops the
// compiler vectorises (32 x 32 -> 64-bit multiplies), the same bytes whatever the thread count.
#include <cstdint>

namespace sarsnap::core {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

/// splitmix64's output function (Steele, Lea and Flood 2014): a bijective 64-bit mix.
constexpr std::uint64_t splitmix64Mix(std::uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// Uniform in [0, 1) from the top 53 bits of a 64-bit value.
constexpr double unitInterval(std::uint64_t z) { return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0); }

/// Uniform in [0, 1) for pixel (row, col) under `seed`: a counter-based draw, no state.
constexpr double uniformAt(std::uint64_t seed, int row, int col)
{
    const std::uint64_t counter = seed * kGoldenGamma ^ (static_cast<std::uint64_t>(row) << 32 | static_cast<std::uint32_t>(col));
    return unitInterval(splitmix64Mix(counter + kGoldenGamma));
}

/// Philox4x32-10 of a 128-bit counter (c0..c3) under a 64-bit key: four uniform 32-bit words.
inline void philox4x32(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2, std::uint32_t c3, std::uint32_t k0, std::uint32_t k1,
                       std::uint32_t out[4])
{
    for (int round = 0; round < 10; ++round) {
        const std::uint64_t p0 = static_cast<std::uint64_t>(0xD2511F53u) * c0;
        const std::uint64_t p1 = static_cast<std::uint64_t>(0xCD9E8D57u) * c2;
        const std::uint32_t n0 = static_cast<std::uint32_t>(p1 >> 32) ^ c1 ^ k0, n1 = static_cast<std::uint32_t>(p1);
        const std::uint32_t n2 = static_cast<std::uint32_t>(p0 >> 32) ^ c3 ^ k1, n3 = static_cast<std::uint32_t>(p0);
        c0 = n0;
        c1 = n1;
        c2 = n2;
        c3 = n3;
        k0 += 0x9E3779B9u;
        k1 += 0xBB67AE85u;
    }
    out[0] = c0;
    out[1] = c1;
    out[2] = c2;
    out[3] = c3;
}

/// Uniforms in (0, 1) (24-bit, centred in their bins, never 0 or 1) for pixels (row, 0..n-1)
/// under `seed`: Philox on counter (col / 4, row, 0, 0), the four words for four neighbouring
/// columns. A pure function of (seed, row, col).
inline void philoxUniformRow(std::uint64_t seed, int row, int n, float* out)
{
    const std::uint32_t k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
    const int blocks = (n + 3) / 4;
    alignas(16) std::uint32_t w[4];
    constexpr float kScale = 1.0f / 16777216.0f;
    const int full = n / 4;
    for (int j = 0; j < full; ++j) { // the loop the compiler vectorises (blocks are independent)
        philox4x32(static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(row), 0u, 0x5a52u, k0, k1, w);
        for (int q = 0; q < 4; ++q) out[4 * j + q] = (static_cast<float>(w[q] >> 8) + 0.5f) * kScale;
    }
    for (int j = full; j < blocks; ++j) {
        philox4x32(static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(row), 0u, 0x5a52u, k0, k1, w);
        for (int q = 0; q < 4 && 4 * j + q < n; ++q) out[4 * j + q] = (static_cast<float>(w[q] >> 8) + 0.5f) * kScale;
    }
}

/// splitmix64 as a sequential generator.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() { return splitmix64Mix(state_ += kGoldenGamma); }
    double uniform() { return unitInterval(next()); } ///< [0, 1)

private:
    std::uint64_t state_;
};

} // namespace sarsnap::core
