#include "meander/sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meander::sim {
namespace {

constexpr double kAxle = 0.309;

TEST(IntegrateArc, StraightMotionMovesAlongTheHeading) {
  const Pose2 p = IntegrateArc({1.0, 2.0, kPi / 2}, 0.1, 0.1, kAxle);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.1, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(IntegrateArc, TurnOnTheSpotKeepsThePosition) {
  const Pose2 p = IntegrateArc({0.5, 0.5, 0.0}, -0.05, 0.05, kAxle);
  EXPECT_NEAR(p.x, 0.5, 1e-12);
  EXPECT_NEAR(p.y, 0.5, 1e-12);
  EXPECT_NEAR(p.theta, 0.1 / kAxle, 1e-12);
}

TEST(IntegrateArc, ManySmallStepsTraceTheExactCircle) {
  // Constant wheel speeds drive a circle of radius R = b/2 (v_r + v_l)/(v_r - v_l) about a fixed
  // centre; exact integration must stay on it whatever the step count.
  const double vl = 0.09, vr = 0.11, dt = 0.1;
  const double radius = kAxle / 2 * (vr + vl) / (vr - vl);
  const Eigen::Vector2d centre(0.0, radius);  // start at the origin heading +x, turning left
  Pose2 p;
  for (int i = 0; i < 1000; ++i) {
    p = IntegrateArc(p, vl * dt, vr * dt, kAxle);
    ASSERT_NEAR((p.position() - centre).norm(), radius, 1e-9) << "step " << i;
  }
  // After t = 100 s the heading has turned by omega * t.
  EXPECT_NEAR(AngleDiff(p.theta, WrapAngle((vr - vl) / kAxle * 100.0)), 0.0, 1e-9);
  // One big step equals the many small ones (the arc is exact, not an Euler approximation).
  const Pose2 q = IntegrateArc({}, vl * 20.0, vr * 20.0, kAxle);
  Pose2 r;
  for (int i = 0; i < 200; ++i) r = IntegrateArc(r, vl * dt, vr * dt, kAxle);
  EXPECT_NEAR(q.x, r.x, 1e-9);
  EXPECT_NEAR(q.y, r.y, 1e-9);
  EXPECT_NEAR(AngleDiff(q.theta, r.theta), 0.0, 1e-9);
}

}  // namespace
}  // namespace meander::sim
