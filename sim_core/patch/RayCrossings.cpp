#include "patch/RayCrossings.h"

#include "base/CpuDispatch.h"

#include <algorithm>

// The AVX-512 versions are compiled whatever the build's baseline (SARSNAP_AVX512_TARGET on each
// function) and taken only where the CPU has AVX-512 (cpuHasAvx512()); elsewhere the plain loops.
#ifdef SARSNAP_HAVE_AVX512_PATHS
// GCC 12 warns inside its own AVX-512 headers (the _mm512_undefined_* they start from, GCC bug
// 105593): nothing of ours is uninitialised.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

namespace sarsnap::core {

namespace {

inline double tangentOf(const RayLine& L, int k, double h) { return (L.A - h) * L.invDy * L.invLength[k] + L.curve * L.length[k]; }

inline void joinHorizon(int k, bool join, double t, const double* T, double* H)
{
    const double before = join ? (T[k] < H[k] ? T[k] : H[k]) : H[k];
    H[k] = t < before ? t : before;
}

#ifdef SARSNAP_HAVE_AVX512_PATHS
/// Eight rays from k: their pixels and fractions (as heightAlong finds them).
SARSNAP_AVX512_TARGET inline __m256i pixelsAt(const RayLine& L, int k, int n, __m512d& f)
{
    const __m512d zero = _mm512_setzero_pd(), hi = _mm512_set1_pd(n - 1.0);
    __m512d u = _mm512_add_pd(_mm512_set1_pd(L.uo), _mm512_mul_pd(_mm512_loadu_pd(L.slope + k), _mm512_set1_pd(L.dy)));
    u = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(u, zero, _CMP_LT_OQ), u, zero);
    u = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(hi, u, _CMP_LT_OQ), u, hi);
    const __m256i i = _mm256_min_epi32(_mm512_cvttpd_epi32(u), _mm256_set1_epi32(n - 2));
    f = _mm512_sub_pd(u, _mm512_cvtepi32_pd(i));
    return i;
}

/// Where eight pixels i (and i + 1) lie in one window of 16 from `base`: their offsets, or false
/// when they are spread wider. Needs n >= 16.
SARSNAP_AVX512_TARGET inline bool inWindow(__m256i i, int n, int& base, __m256i& at)
{
    base = std::min(_mm256_cvtsi256_si32(i), n - 16);
    at = _mm256_sub_epi32(i, _mm256_set1_epi32(base));
    return _mm256_cmp_epu32_mask(at, _mm256_set1_epi32(14), _MM_CMPINT_LE) == 0xFF;
}

/// a[i] + f (a[i + 1] - a[i]) for the eight rays: from the window at `base`, or pixel by pixel.
SARSNAP_AVX512_TARGET inline __m512d alongAt8(const float* a, bool windowed, int base, __m256i at, __m256i i, __m512d f)
{
    __m256 ai, ai1;
    if (windowed) {
        const __m512 w = _mm512_loadu_ps(a + base);
        const __m512i idx = _mm512_zextsi256_si512(at); // zero-extended: no undefined upper half
        ai = _mm512_castps512_ps256(_mm512_permutexvar_ps(idx, w));
        ai1 = _mm512_castps512_ps256(_mm512_permutexvar_ps(_mm512_add_epi32(idx, _mm512_set1_epi32(1)), w));
    } else {
        alignas(32) int c[8];
        alignas(32) float x[8], y[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(c), i);
        for (int j = 0; j < 8; ++j) {
            x[j] = a[c[j]];
            y[j] = a[c[j] + 1];
        }
        ai = _mm256_load_ps(x);
        ai1 = _mm256_load_ps(y);
    }
    return _mm512_add_pd(_mm512_cvtps_pd(ai), _mm512_mul_pd(f, _mm512_cvtps_pd(_mm256_sub_ps(ai1, ai))));
}

/// Eight rays from k where they cross the line: pixels, fractions and where to read them.
struct Crossing8 {
    __m512d f;
    __m256i i, at;
    int base = 0;
    bool windowed = false;
    SARSNAP_AVX512_TARGET Crossing8(const RayLine& L, int k, int n) : i(pixelsAt(L, k, n, f)) { windowed = inWindow(i, n, base, at); }
    SARSNAP_AVX512_TARGET __m512d along(const float* a) const { return alongAt8(a, windowed, base, at, i, f); }
};

SARSNAP_AVX512_TARGET inline __m512d tangentOf8(const RayLine& L, int k, __m512d h)
{
    const __m512d t =
        _mm512_mul_pd(_mm512_mul_pd(_mm512_sub_pd(_mm512_set1_pd(L.A), h), _mm512_set1_pd(L.invDy)), _mm512_loadu_pd(L.invLength + k));
    return _mm512_add_pd(t, _mm512_mul_pd(_mm512_set1_pd(L.curve), _mm512_loadu_pd(L.length + k)));
}

/// Eight of v's values at base + idx (idx 0..15): two loads and a permute.
SARSNAP_AVX512_TARGET inline __m512d windowOf(const double* v, int base, __m512i idx)
{
    return _mm512_permutex2var_pd(_mm512_loadu_pd(v + base), idx, _mm512_loadu_pd(v + base + 8));
}
#endif

} // namespace

namespace exact {

// Cloned for AVX2 and AVX-512 (base/CpuDispatch.h): the whole loops on a CPU without AVX-512, the
// tails of the AVX-512 versions on one with it.
SARSNAP_VECTOR_CLONES void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T)
{
    for (int k = ka; k < kb; ++k) T[k] = tangentOf(L, k, heightAlong(a, n, L.uo + L.slope[k] * L.dy));
}

SARSNAP_VECTOR_CLONES void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n,
                                           const double* T, double* H)
{
    for (int k = ka; k < kb; ++k) joinHorizon(k, join, tangentOf(L, k, heightBetween(a, b, n, L.uo + L.slope[k] * L.dy)), T, H);
}

SARSNAP_VECTOR_CLONES int judgeColumns(int lo, int hi, double kAt0, double kPerColumn, int kLast, int ka, int kb,
                                       const double* __restrict T, const double* __restrict H, const double* __restrict E,
                                       std::uint8_t* __restrict m)
{
    // Restrict and no branch: GCC vectorises this loop (a byte store could alias the doubles).
    int hidden = 0;
    for (int c = lo; c < hi; ++c) {
        int k = rayOfColumn(c, kAt0, kPerColumn, kLast);
        k = k < ka ? ka : k > kb ? kb : k;
        const double t = T[k];
        const bool lit = t <= H[k] + 1e-12;
        m[c] = lit ? 1 : 0;
        hidden += (!lit & (t > E[k])) ? 1 : 0;
    }
    return hidden;
}

} // namespace exact

#ifdef SARSNAP_HAVE_AVX512_PATHS
namespace avx512 {

SARSNAP_AVX512_TARGET void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T)
{
    int k = ka;
    if (n >= 16)
        for (; k + 8 <= kb; k += 8) _mm512_storeu_pd(T + k, tangentOf8(L, k, Crossing8(L, k, n).along(a)));
    exact::tangentsAlong(L, k, kb, a, n, T);
}

SARSNAP_AVX512_TARGET void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n,
                                           const double* T, double* H)
{
    int k = ka;
    if (n >= 16)
        for (; k + 8 <= kb; k += 8) {
            const Crossing8 x(L, k, n);
            const __m512d h = _mm512_mul_pd(_mm512_set1_pd(0.5), _mm512_add_pd(x.along(a), x.along(b)));
            const __m512d t = tangentOf8(L, k, h);
            __m512d before = _mm512_loadu_pd(H + k);
            if (join) before = _mm512_min_pd(_mm512_loadu_pd(T + k), before); // T < H ? T : H
            _mm512_storeu_pd(H + k, _mm512_min_pd(t, before));                // t < before ? t : before
        }
    exact::horizonsBetween(L, k, kb, join, a, b, n, T, H);
}

SARSNAP_AVX512_TARGET int judgeColumns(int lo, int hi, double kAt0, double kPerColumn, int kLast, int ka, int kb, const double* T,
                                       const double* H, const double* E, std::uint8_t* m)
{
    // The windows stay inside ka..kb, the rays of the caller's band that cross this line: the
    // other bands' threads write their own rays' T and H meanwhile.
    int hidden = 0, c = lo;
    if (kb - ka >= 15) {
        const __m512d iota = _mm512_set_pd(7, 6, 5, 4, 3, 2, 1, 0);
        const __m256i zero = _mm256_setzero_si256(), last = _mm256_set1_epi32(kLast), lo8 = _mm256_set1_epi32(ka),
                      hi8 = _mm256_set1_epi32(kb);
        for (; c + 8 <= hi; c += 8) {
            // rayOfColumn, then the clamp to ka..kb (ka <= kb).
            const __m512d x = _mm512_add_pd(
                _mm512_add_pd(_mm512_set1_pd(kAt0), _mm512_mul_pd(_mm512_add_pd(_mm512_set1_pd(c), iota), _mm512_set1_pd(kPerColumn))),
                _mm512_set1_pd(0.5));
            __m256i k = _mm256_min_epi32(_mm256_max_epi32(_mm512_cvttpd_epi32(x), zero), last);
            k = _mm256_min_epi32(_mm256_max_epi32(k, lo8), hi8);
            const int base = std::min(_mm256_cvtsi256_si32(k), kb - 15);
            const __m256i at = _mm256_sub_epi32(k, _mm256_set1_epi32(base));
            if (_mm256_cmp_epu32_mask(at, _mm256_set1_epi32(15), _MM_CMPINT_LE) != 0xFF) {
                hidden += exact::judgeColumns(c, c + 8, kAt0, kPerColumn, kLast, ka, kb, T, H, E, m);
                continue;
            }
            const __m512i idx = _mm512_cvtepi32_epi64(at);
            const __m512d t = windowOf(T, base, idx);
            const __mmask8 lit = _mm512_cmp_pd_mask(t, _mm512_add_pd(windowOf(H, base, idx), _mm512_set1_pd(1e-12)), _CMP_LE_OQ);
            const __mmask8 above = _mm512_cmp_pd_mask(t, windowOf(E, base, idx), _CMP_GT_OQ);
            _mm_storel_epi64(reinterpret_cast<__m128i*>(m + c), _mm_maskz_set1_epi8(lit, 1));
            hidden += __builtin_popcount(static_cast<unsigned>(above & static_cast<__mmask8>(~lit)));
        }
    }
    return hidden + exact::judgeColumns(c, hi, kAt0, kPerColumn, kLast, ka, kb, T, H, E, m);
}

} // namespace avx512
#endif

bool rayCrossingsVectorised() { return cpuHasAvx512(); }

void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T)
{
#ifdef SARSNAP_HAVE_AVX512_PATHS
    if (cpuHasAvx512()) return avx512::tangentsAlong(L, ka, kb, a, n, T);
#endif
    exact::tangentsAlong(L, ka, kb, a, n, T);
}

void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H)
{
#ifdef SARSNAP_HAVE_AVX512_PATHS
    if (cpuHasAvx512()) return avx512::horizonsBetween(L, ka, kb, join, a, b, n, T, H);
#endif
    exact::horizonsBetween(L, ka, kb, join, a, b, n, T, H);
}

int judgeColumns(int lo, int hi, double kAt0, double kPerColumn, int kLast, int ka, int kb, const double* T, const double* H,
                 const double* E, std::uint8_t* m)
{
#ifdef SARSNAP_HAVE_AVX512_PATHS
    if (cpuHasAvx512()) return avx512::judgeColumns(lo, hi, kAt0, kPerColumn, kLast, ka, kb, T, H, E, m);
#endif
    return exact::judgeColumns(lo, hi, kAt0, kPerColumn, kLast, ka, kb, T, H, E, m);
}

} // namespace sarsnap::core
