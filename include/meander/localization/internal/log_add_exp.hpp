#pragma once
// log(exp(a) + exp(b)) without overflow or underflow. The corrections' outlier mixtures
// log((1 − ε) L + ε U) add their two terms this way, with a = log(1 − ε) + log L, b = log(ε U):
// L of a far-off particle is far below the smallest double, its log is not.

#include <algorithm>
#include <cmath>

namespace meander::localization::internal {

inline double LogAddExp(double a, double b) {
  const double hi = std::max(a, b), lo = std::min(a, b);
  return hi + std::log1p(std::exp(lo - hi));
}

}  // namespace meander::localization::internal
