#pragma once
// Run-time choice of instruction set for the hot loops. The build's baseline is x86-64-v2 (the
// package runs on any CPU since about 2009); the loops written for the vectoriser are compiled
// again for AVX2 and AVX-512 (SARSNAP_VECTOR_CLONES, GCC's target_clones: the loader picks one
// clone per function from the CPU, once), and the explicit AVX-512 paths (patch/RayCrossings,
// base/Kernel) are compiled with SARSNAP_AVX512_TARGET and taken where cpuHasAvx512() says so.
// Every path does the same IEEE operations in the same order (-ffp-contract=off: no fused
// multiply-add), so the bytes do not depend on the CPU.
//
// Put SARSNAP_VECTOR_CLONES on the function that holds the loop (a lambda too, after its
// parameter list): what it calls inline is compiled into each clone; what it calls out of line is
// not. Without clones (clang, which does not clone lambdas; -march=native builds, whose baseline
// is already the machine's; ThreadSanitizer builds, where the clones' resolvers run during
// relocation, before the TSan runtime they are instrumented for, and crash; other architectures)
// the macro is empty.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(SARSNAP_NATIVE_ARCH) && !defined(__SANITIZE_THREAD__)
#define SARSNAP_VECTOR_CLONES __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define SARSNAP_VECTOR_CLONES
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
/// The explicit AVX-512 paths exist (compiled for AVX-512 F, VL and BW whatever the baseline).
#define SARSNAP_HAVE_AVX512_PATHS 1
#define SARSNAP_AVX512_TARGET __attribute__((target("avx512f,avx512vl,avx512bw")))
#endif

namespace sarsnap::core {

/// The CPU runs AVX-512 F, VL and BW (and the OS saves their registers): asked once, then cached.
inline bool cpuHasAvx512()
{
#ifdef SARSNAP_HAVE_AVX512_PATHS
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
    }();
    return has;
#else
    return false;
#endif
}

} // namespace sarsnap::core
