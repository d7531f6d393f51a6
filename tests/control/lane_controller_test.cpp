#include "meander/control/lane_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace meander::control {
namespace {

constexpr double kHalfAxle = 0.1545, kDt = 0.1;

// Noise-free differential-drive step (the test's own oracle, independent of sim).
Pose2 Move(const Pose2& p, const WheelCommand& c) {
  const double dl = c.v_left * kDt, dr = c.v_right * kDt;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / (2 * kHalfAxle);
  return {p.x + ds * std::cos(p.theta + dth / 2), p.y + ds * std::sin(p.theta + dth / 2),
          WrapAngle(p.theta + dth)};
}

TEST(LaneController, ConvergesOntoTheLaneFromTenCentimetresOffWithoutOscillating) {
  for (const double start_offset : {0.1, -0.1}) {
    const Lane lane{{0.0, 0.0}, 0.0};
    SteeringController c({});
    Pose2 p{0.0, start_offset, 0.0};
    double worst_overshoot = 0.0;
    int sign_changes = 0;
    double previous = start_offset;
    for (int i = 0; i < 300; ++i) {
      p = Move(p, c.FollowLane(lane, p, kDt));
      const double u = lane.Offset(p.position());
      if (u * start_offset < 0) worst_overshoot = std::max(worst_overshoot, std::abs(u));
      if (u * previous < 0) ++sign_changes;
      previous = u;
    }
    const double u_end = lane.Offset(p.position());
    EXPECT_LT(std::abs(u_end), 0.002) << "start " << start_offset;
    EXPECT_LT(worst_overshoot, 0.002) << "start " << start_offset;
    EXPECT_LE(sign_changes, 1) << "start " << start_offset;
    EXPECT_NEAR(AngleDiff(p.theta, lane.angle), 0.0, 0.01);
    EXPECT_GT(p.x, 2.5);  // it kept going along the lane at about v0
  }
}

TEST(LaneController, TheWrongIntegralSignWouldBeUnstable) {
  // Guards the sign choice documented in the header: flipping the I-term diverges.
  LaneControllerOptions o;
  o.k_i = -0.1;
  SteeringController c(o);
  const Lane lane{{0.0, 0.0}, 0.0};
  Pose2 p{0.0, 0.1, 0.0};
  double worst = 0.0;
  for (int i = 0; i < 300; ++i) {
    p = Move(p, c.FollowLane(lane, p, kDt));
    worst = std::max(worst, std::abs(lane.Offset(p.position())));
  }
  EXPECT_GT(worst, 0.2);
}

TEST(LaneController, IntegralTermRemovesASystematicTurnBias) {
  // A right wheel that runs 5 % fast (the paper's eta) leaves no steady offset thanks to the I-term.
  const Lane lane{{0.0, 0.0}, 0.3};
  SteeringController c({});
  Pose2 p{0.0, 0.0, 0.3};
  for (int i = 0; i < 600; ++i) {
    WheelCommand cmd = c.FollowLane(lane, p, kDt);
    cmd.v_left *= 0.975;
    cmd.v_right *= 1.025;
    p = Move(p, cmd);
  }
  EXPECT_LT(std::abs(lane.Offset(p.position())), 0.002);
}

TEST(LaneController, HeadingControllerTurnsTowardTheHeading) {
  SteeringController c({});
  Pose2 p{0.0, 0.0, 0.2};
  for (int i = 0; i < 100; ++i) p = Move(p, c.FollowHeading(0.0, p, kDt));
  EXPECT_NEAR(p.theta, 0.0, 0.01);
}

TEST(TurnOnSpot, TurnsNinetyDegreesExactlyAtTheTurnSpeed) {
  for (const double target : {kPi / 2, -kPi / 2}) {
    Pose2 p{1.0, 1.0, 0.0};
    int cycles = 0;
    while (std::abs(AngleDiff(target, p.theta)) > 1e-12 && cycles < 100) {
      const WheelCommand w = TurnOnSpot(target, p, 0.1, kHalfAxle, kDt);
      EXPECT_LE(std::abs(w.v_left), 0.1 + 1e-12);
      EXPECT_DOUBLE_EQ(w.v_left, -w.v_right);
      p = Move(p, w);
      ++cycles;
    }
    EXPECT_EQ(cycles, static_cast<int>(std::ceil(kPi / 2 * kHalfAxle / 0.01)));
    EXPECT_NEAR(p.x, 1.0, 1e-12);
  }
}

TEST(Lane, ParallelLaneIsOffsetAndReversed) {
  const Lane lane{{1.0, 1.0}, 0.0};
  const Lane next = lane.Parallel(0.3, true, {3.0, 1.2});
  EXPECT_NEAR(next.start.x(), 3.0, 1e-12);
  EXPECT_NEAR(next.start.y(), 1.3, 1e-12);
  EXPECT_NEAR(std::abs(next.angle), kPi, 1e-12);
  EXPECT_NEAR(next.Offset({2.0, 1.3}), 0.0, 1e-12);
  EXPECT_NEAR(lane.Offset({2.0, 1.3}), 0.3, 1e-12);
}

}  // namespace
}  // namespace meander::control
