// ICEPLAN_KKT_VECTOR_CLONES, put before a function definition of the KKT kernels' callers.
//
// The factorization's and solve's functions are compiled twice, for AVX2 and for baseline
// x86-64, and the loader picks one (GCC function multiversioning): the inlined kernels then run
// 4 doubles per instruction where the CPU has AVX2. Deliberately not "fma": a fused multiply-add
// rounds once instead of twice, so results would differ between machines; with AVX2 alone both
// versions do the same IEEE operations in the same order and give bit-identical results.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define ICEPLAN_KKT_HAS_VECTOR_CLONES 1
#define ICEPLAN_KKT_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ICEPLAN_KKT_HAS_VECTOR_CLONES 0
#define ICEPLAN_KKT_VECTOR_CLONES
#endif

namespace iceplan::kkt {

// Whether the AVX2 versions run. The kernels written on GCC vectors (kernels::Vec) pay only
// there: without AVX a 4-wide Vec is two SSE2 halves that GCC keeps in memory, so the baseline
// versions call the kernels' _scalar forms (the same sums in the same order) instead.
inline bool wide_vectors() {
#if ICEPLAN_KKT_HAS_VECTOR_CLONES
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

}  // namespace iceplan::kkt
