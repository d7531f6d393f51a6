#pragma once
// Not API: a branch-free exp for the homing correction's inner loop (paper §3.3), written so
// that the compiler vectorises it (std::exp is a library call per element and costs most of
// the 3 × 100 × 100 correction step). Relative error below 1e-15 on [-708, 0] (tested); the
// result is exactly 1 at 0. The input must lie in [-708, 0] (e^-708 ≈ 3e-308, the smallest
// normal double's order): there is no clamp, because a compare-and-select keeps GCC from
// vectorising the loop; callers guarantee the range.

#include <bit>
#include <cstdint>

namespace meander::localization::internal {

inline double FastExpNonPositive(double x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 split in two (Cody & Waite)
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kMagic = 6755399441055744.0;  // 1.5 · 2^52: adding it rounds to an integer

  // x = k ln 2 + r, |r| <= ln2 / 2; the integer k sits in the low mantissa bits of t.
  const double t = x * kLog2e + kMagic;
  const double k = t - kMagic;
  double r = x - k * kLn2Hi;
  r = r - k * kLn2Lo;
  // e^r by its Taylor series to degree 12 (remainder < 2e-16 for |r| <= 0.347), Horner form.
  double p = 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  // 2^k from the bits of t: its low 12 bits are k mod 4096, and k + 1023 lies in [1, 1023].
  const uint64_t bits = (std::bit_cast<uint64_t>(t) + 1023u) << 52;
  return p * std::bit_cast<double>(bits);
}

}  // namespace meander::localization::internal
