#include "base/Kernel.h"

#include "base/CpuDispatch.h"
#include "base/Error.h"

#include <opencv2/imgproc.hpp>

#ifdef SARSNAP_HAVE_AVX512_PATHS
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <string>

namespace sarsnap::core {

cv::Mat normalizedKernel(int rows, int cols, const std::vector<double>& k, const char* name)
{
    if (rows < 1 || cols < 1 || static_cast<int>(k.size()) != rows * cols)
        throw InputError(
            describe("params", name, "needs rows x cols = " + std::to_string(rows * cols) + " values, got " + std::to_string(k.size())));
    double sum = 0;
    for (double v : k) {
        if (!std::isfinite(v)) throw InputError(describe("params", name, "holds a value that is not finite"));
        sum += v;
    }
    if (std::abs(sum) < 1e-12) throw InputError(describe("params", name, "sums to zero (a kernel of zeros blacks out the image)"));
    cv::Mat m(rows, cols, CV_64F);
    for (int i = 0; i < rows * cols; ++i) m.at<double>(i / cols, i % cols) = k[i] / sum;
    return m;
}

namespace {

// Cloned for AVX2 and AVX-512 (base/CpuDispatch.h): byte adds, 32 or 64 a vector.
SARSNAP_VECTOR_CLONES [[gnu::noinline]] void addBytes(std::uint8_t* __restrict to, const std::uint8_t* __restrict from, int n)
{
    for (int x = 0; x < n; ++x) to[x] = static_cast<std::uint8_t>(to[x] + from[x]);
}

#ifdef SARSNAP_HAVE_AVX512_PATHS
/// lookUp's first pixels, sixteen at a time, where the counts reach at most 15: returns how many
/// it did (a multiple of 16).
SARSNAP_AVX512_TARGET int lookUp16(const std::uint8_t* __restrict count, const float* __restrict table, float* __restrict o, int n)
{
    int x = 0;
    const __m512 tv = _mm512_loadu_ps(table); // the table holds 256
    for (; x + 16 <= n; x += 16) {
        // The zero-masked forms (all lanes kept): the plain ones start from an undefined
        // register, which GCC 12 warns about inside its own header (GCC bug 105593).
        const __m512i i = _mm512_maskz_cvtepu8_epi32(0xFFFF, _mm_loadu_si128(reinterpret_cast<const __m128i*>(count + x)));
        _mm512_storeu_ps(o + x, _mm512_maskz_permutexvar_ps(0xFFFF, i, tv));
    }
    return x;
}
#endif

/// o[x] = table[count[x]]; where the counts reach at most 15 (`entries` <= 16: a kernel of up
/// to 15 taps, the preset's 3 x 3 among them) and the CPU has AVX-512, the table's first 16
/// values sit in one register, sixteen pixels a permute (which reads the low 4 bits of each count).
[[gnu::noinline]] void lookUp(const std::uint8_t* __restrict count, const float* __restrict table, int entries, float* __restrict o, int n)
{
    int x = 0;
#ifdef SARSNAP_HAVE_AVX512_PATHS
    if (entries <= 16 && cpuHasAvx512()) x = lookUp16(count, table, o, n);
#endif
    for (; x < n; ++x) o[x] = table[count[x]];
}

SARSNAP_VECTOR_CLONES [[gnu::noinline]] std::uint8_t orOf(const std::uint8_t* __restrict m, int n)
{
    std::uint8_t a = 0;
    for (int x = 0; x < n; ++x) a |= m[x];
    return a;
}

} // namespace

cv::Mat filterMask(const cv::Mat& mask, const cv::Mat& kernel)
{
    cv::Mat kf;
    kernel.convertTo(kf, CV_32F); // what filter2D does with a kernel for float images
    const float w = kf.at<float>(0, 0);
    bool uniform = w != 0 && kf.isContinuous();
    for (int i = 0; uniform && i < static_cast<int>(kf.total()); ++i) uniform = kf.ptr<float>(0)[i] == w;
    const int R = kf.rows, C = kf.cols, ay = R / 2, ax = C / 2, rows = mask.rows, cols = mask.cols;
    auto generic = [&] {
        cv::Mat mf, out;
        mask.convertTo(mf, CV_32F);
        cv::filter2D(mf, out, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
        return out;
    };
    // filter2D sums directly only below 50 taps (from 50 or 130, depending on the CPU, it filters
    // by DFT, whose sums are not these); the counts then fit a byte.
    if (!uniform || mask.type() != CV_8U || R * C >= 50 || rows < 1 || cols < 1) return generic();
    // Every byte count has an entry: a mask with other values (found below, then filtered by
    // filter2D) can make counts above R C, and the lookup must not read past the table first.
    std::vector<float> table(256);
    table[0] = 0.0f;
    for (std::size_t n = 1; n < table.size(); ++n) table[n] = table[n - 1] + w;
    cv::Mat out(rows, cols, CV_32F);
    std::atomic<bool> binary{true};
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
        // A row of vertical sums with the replicated columns on either side.
        std::vector<std::uint8_t> padded(static_cast<std::size_t>(cols + C - 1)), count(static_cast<std::size_t>(cols));
        std::uint8_t* v = padded.data() + ax;
        std::uint8_t seen = 0;
        for (int y = range.start; y < range.end; ++y) {
            std::fill(v, v + cols, std::uint8_t{0});
            for (int i = 0; i < R; ++i) {
                const std::uint8_t* m = mask.ptr<std::uint8_t>(std::clamp(y + i - ay, 0, rows - 1));
                addBytes(v, m, cols);
                if (i == ay) seen |= orOf(m, cols); // each row once, as the centre row
            }
            std::fill(padded.data(), v, v[0]);
            std::fill(v + cols, padded.data() + padded.size(), v[cols - 1]);
            // Horizontal sums, one kernel column at a time (byte adds the compiler vectorises),
            // then the table.
            std::copy(padded.data(), padded.data() + cols, count.data());
            for (int j = 1; j < C; ++j) addBytes(count.data(), padded.data() + j, cols);
            float* o = out.ptr<float>(y);
            lookUp(count.data(), table.data(), R * C + 1, o, cols);
        }
        if (seen > 1) binary = false;
    });
    return binary ? out : generic();
}

} // namespace sarsnap::core
