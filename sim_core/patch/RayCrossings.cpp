#include "patch/RayCrossings.h"

#include <algorithm>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define SARSNAP_RAY_CROSSINGS_AVX512 1
#endif

namespace sarsnap::core {

namespace {

/// The column u clamped to 0..n - 1: its pixel i (at most n - 2, so that i + 1 is on the row)
/// and the fraction past it. Selects, not std::clamp, in the order the vector code compares.
inline double fractionAt(double u, int n, int& i)
{
    const double hi = n - 1.0;
    u = u < 0.0 ? 0.0 : hi < u ? hi : u;
    i = static_cast<int>(u);
    i = n - 2 < i ? n - 2 : i;
    return u - i;
}

inline double alongAt(const float* a, int i, double f) { return a[i] + f * (a[i + 1] - a[i]); }

inline double tangentOf(const RayLine& L, int k, double h) { return (L.A - h) * L.invDy * L.invLength[k] + L.curve * L.length[k]; }

inline void joinHorizon(int k, bool join, double t, const double* T, double* H)
{
    const double before = join ? (T[k] < H[k] ? T[k] : H[k]) : H[k];
    H[k] = t < before ? t : before;
}

#ifdef SARSNAP_RAY_CROSSINGS_AVX512
/// Eight rays from k: their pixels (as fractionAt) and fractions.
inline __m256i pixelsAt(const RayLine& L, int k, int n, __m512d& f)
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
inline bool inWindow(__m256i i, int n, int& base, __m256i& at)
{
    base = std::min(_mm256_cvtsi256_si32(i), n - 16);
    at = _mm256_sub_epi32(i, _mm256_set1_epi32(base));
    return _mm256_cmp_epu32_mask(at, _mm256_set1_epi32(14), _MM_CMPINT_LE) == 0xFF;
}

/// a[i] + f (a[i + 1] - a[i]) for the eight rays: from the window at `base`, or pixel by pixel.
inline __m512d alongAt8(const float* a, bool windowed, int base, __m256i at, __m256i i, __m512d f)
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

inline __m512d tangentOf8(const RayLine& L, int k, __m512d h)
{
    const __m512d t = _mm512_mul_pd(_mm512_mul_pd(_mm512_sub_pd(_mm512_set1_pd(L.A), h), _mm512_set1_pd(L.invDy)), _mm512_loadu_pd(L.invLength + k));
    return _mm512_add_pd(t, _mm512_mul_pd(_mm512_set1_pd(L.curve), _mm512_loadu_pd(L.length + k)));
}
#endif

} // namespace

namespace exact {

void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T)
{
    for (int k = ka; k < kb; ++k) {
        int i = 0;
        const double f = fractionAt(L.uo + L.slope[k] * L.dy, n, i);
        T[k] = tangentOf(L, k, alongAt(a, i, f));
    }
}

void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H)
{
    for (int k = ka; k < kb; ++k) {
        int i = 0;
        const double f = fractionAt(L.uo + L.slope[k] * L.dy, n, i);
        joinHorizon(k, join, tangentOf(L, k, 0.5 * (alongAt(a, i, f) + alongAt(b, i, f))), T, H);
    }
}

} // namespace exact

#ifdef SARSNAP_RAY_CROSSINGS_AVX512

bool rayCrossingsVectorised() { return true; }

void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T)
{
    int k = ka;
    if (n >= 16)
        for (; k + 8 <= kb; k += 8) {
            __m512d f;
            const __m256i i = pixelsAt(L, k, n, f);
            int base = 0;
            __m256i at;
            const bool windowed = inWindow(i, n, base, at);
            _mm512_storeu_pd(T + k, tangentOf8(L, k, alongAt8(a, windowed, base, at, i, f)));
        }
    exact::tangentsAlong(L, k, kb, a, n, T);
}

void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H)
{
    int k = ka;
    if (n >= 16)
        for (; k + 8 <= kb; k += 8) {
            __m512d f;
            const __m256i i = pixelsAt(L, k, n, f);
            int base = 0;
            __m256i at;
            const bool windowed = inWindow(i, n, base, at);
            const __m512d h = _mm512_mul_pd(_mm512_set1_pd(0.5), _mm512_add_pd(alongAt8(a, windowed, base, at, i, f), alongAt8(b, windowed, base, at, i, f)));
            const __m512d t = tangentOf8(L, k, h);
            __m512d before = _mm512_loadu_pd(H + k);
            if (join) before = _mm512_min_pd(_mm512_loadu_pd(T + k), before); // T < H ? T : H
            _mm512_storeu_pd(H + k, _mm512_min_pd(t, before));                 // t < before ? t : before
        }
    exact::horizonsBetween(L, k, kb, join, a, b, n, T, H);
}

#else

bool rayCrossingsVectorised() { return false; }

void tangentsAlong(const RayLine& L, int ka, int kb, const float* a, int n, double* T) { exact::tangentsAlong(L, ka, kb, a, n, T); }

void horizonsBetween(const RayLine& L, int ka, int kb, bool join, const float* a, const float* b, int n, const double* T, double* H)
{
    exact::horizonsBetween(L, ka, kb, join, a, b, n, T, H);
}

#endif

} // namespace sarsnap::core
