#include "meander/core/angles.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace meander {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  for (double a = -20.0; a <= 20.0; a += 0.01) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
  }
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
}

TEST(WrapAngle2Pi, MapsIntoZeroTwoPi) {
  EXPECT_DOUBLE_EQ(WrapAngle2Pi(-0.5), kTwoPi - 0.5);
  EXPECT_DOUBLE_EQ(WrapAngle2Pi(kTwoPi), 0.0);
}

TEST(AngleDiff, TakesTheShortWay) {
  EXPECT_NEAR(AngleDiff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(AngleDiff(0.1, -0.1), 0.2, 1e-12);
}

TEST(CircularMean, AcrossTheWrap) {
  const std::vector<double> a{kPi - 0.1, -kPi + 0.1};
  EXPECT_NEAR(std::abs(CircularMean(a)), kPi, 1e-12);
  const std::vector<double> b{0.1, 0.3};
  EXPECT_NEAR(CircularMean(b), 0.2, 1e-12);
  const std::vector<double> w{3.0, 1.0};
  EXPECT_NEAR(CircularMean(b, w), std::atan2(3 * std::sin(0.1) + std::sin(0.3), 3 * std::cos(0.1) + std::cos(0.3)), 1e-12);
}

}  // namespace
}  // namespace meander
