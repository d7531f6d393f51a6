#pragma once
// Compile-time and run-time checks for the vectorised paths of min-warping. The AVX2 code is
// compiled per function with __attribute__((target("avx2,fma"))), so the rest of the build keeps
// the baseline instruction set (SSE2 on x86-64) and the program still runs on a CPU without AVX2;
// the dispatch asks the CPU once. Other compilers and architectures get the portable loops.

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define MEANDER_HOMING_HAVE_AVX2_PATH 1
#include <immintrin.h>
#define MEANDER_TARGET_AVX2 __attribute__((target("avx2,fma")))
#else
#define MEANDER_HOMING_HAVE_AVX2_PATH 0
#endif

#include <algorithm>
#include <cstdint>

namespace meander::homing::internal {

inline bool CpuHasAvx2() {
#if MEANDER_HOMING_HAVE_AVX2_PATH
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
#else
  return false;
#endif
}

// Quantised J²(w) of eq. (2) from the column norms and the dot product, in one fixed sequence of
// float operations that the vector code repeats exactly (the module is compiled with
// -ffp-contract=off, so no multiply-add is fused). The result is rounded to 0..32767.
inline int16_t QuantizedJ2(float na, float nb, float g, float w, float one_minus_w, float units_per_j2) {
  float t1 = na - nb;
  t1 = t1 * t1;
  t1 = t1 * w;
  float t2 = na * nb;
  t2 = t2 - g;
  t2 = t2 * one_minus_w;
  float j2 = t1 + t2;
  j2 = std::max(j2, 0.0f);
  float q = j2 * units_per_j2;
  q = std::min(q, 32767.0f);
  return static_cast<int16_t>(static_cast<int32_t>(q + 0.5f));
}

}  // namespace meander::homing::internal
