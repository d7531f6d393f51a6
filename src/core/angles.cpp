#include "meander/core/angles.hpp"

namespace meander {

double CircularMean(std::span<const double> angles) {
  double s = 0.0, c = 0.0;
  for (double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  return (s == 0.0 && c == 0.0) ? 0.0 : WrapAngle(std::atan2(s, c));
}

double CircularMean(std::span<const double> angles, std::span<const double> weights) {
  double s = 0.0, c = 0.0;
  for (size_t i = 0; i < angles.size(); ++i) {
    s += weights[i] * std::sin(angles[i]);
    c += weights[i] * std::cos(angles[i]);
  }
  return (s == 0.0 && c == 0.0) ? 0.0 : WrapAngle(std::atan2(s, c));
}

}  // namespace meander
