#pragma once
// Angle helpers. Convention (DESIGN.md §3): radians, counter-clockwise positive, wrapped to [-pi, pi).

#include <cmath>
#include <numbers>
#include <span>

namespace meander {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Wraps an angle to [-pi, pi).
inline double WrapAngle(double a) {
  double w = std::fmod(a + kPi, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  double r = w - kPi;
  // fmod can return exactly 2*pi - eps rounding to pi; keep the half-open interval.
  return r >= kPi ? r - kTwoPi : r;
}

// Wraps an angle to [0, 2*pi).
inline double WrapAngle2Pi(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;
}

// Signed smallest difference a - b, in [-pi, pi).
inline double AngleDiff(double a, double b) { return WrapAngle(a - b); }

inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Circular mean atan2(sum sin, sum cos), optionally weighted. Returns 0 for an empty input.
double CircularMean(std::span<const double> angles);
double CircularMean(std::span<const double> angles, std::span<const double> weights);

}  // namespace meander
