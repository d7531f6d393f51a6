#include "meander/planner/path_follower.hpp"

#include <gtest/gtest.h>

#include "meander/core/angles.hpp"

namespace meander::planner {
namespace {

constexpr double kHalfAxle = 0.1545, kDt = 0.1;

// Exact differential-drive motion of one cycle (an arc).
Pose2 Move(const Pose2& p, const control::WheelCommand& c) {
  const double dl = c.v_left * kDt, dr = c.v_right * kDt;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / (2.0 * kHalfAxle);
  if (std::abs(dth) < 1e-12) return {p.x + ds * std::cos(p.theta), p.y + ds * std::sin(p.theta), p.theta};
  const double r = ds / dth;
  return {p.x + r * (std::sin(p.theta + dth) - std::sin(p.theta)),
          p.y - r * (std::cos(p.theta + dth) - std::cos(p.theta)), WrapAngle(p.theta + dth)};
}

double DistanceToPolyline(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  double best = 1e300;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], ab = path[i] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

TEST(PathFollower, FollowsAnLShapedPathAndEndsAtTheRequestedHeading) {
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.5}};
  PathFollower f({}, path, kPi, kHalfAxle);
  Pose2 pose(0.0, 0.0, -kPi / 2);  // facing away from the path: turns first
  double max_dev = 0.0;
  int cycles = 0;
  while (!f.done() && cycles < 2000) {
    pose = Move(pose, f.Step(pose));
    max_dev = std::max(max_dev, DistanceToPolyline(path, pose.position()));
    ++cycles;
  }
  ASSERT_TRUE(f.done()) << pose;
  EXPECT_LT((pose.position() - path.back()).norm(), 0.03 + 1e-9) << pose;
  EXPECT_LT(std::abs(AngleDiff(pose.theta, kPi)), 0.03 + 1e-9) << pose;
  EXPECT_LT(max_dev, 0.12);  // the corner is cut by less than half the look-ahead
  // 3.5 m at 0.1 m/s is 35 s; with the turns well under 60 s.
  EXPECT_LT(cycles, 600);
  EXPECT_EQ(f.Step(pose).v_left, 0.0);
}

TEST(PathFollower, StartingOffThePathConvergesOntoIt) {
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {3.0, 0.0}};
  PathFollower f({}, path, std::nullopt, kHalfAxle);
  Pose2 pose(0.0, 0.15, 0.0);
  double late_dev = 0.0;
  int cycles = 0;
  while (!f.done() && cycles < 2000) {
    pose = Move(pose, f.Step(pose));
    if (pose.x > 1.5) late_dev = std::max(late_dev, std::abs(pose.y));
    ++cycles;
  }
  ASSERT_TRUE(f.done());
  EXPECT_LT(late_dev, 0.01);
}

TEST(PathFollower, ALateralShiftIsHeldAndReportedAsOffset) {
  // The sweep's edge hugging: the followed line moves 0.08 m to the left of the path; the body
  // settles on it, the reported offset says so, and the path end counts as reached there.
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {3.0, 0.0}};
  PathFollowerOptions o;
  o.lookahead = 0.1;
  PathFollower f(o, path, std::nullopt, kHalfAxle);
  f.SetLateralShift(0.08);
  Pose2 pose(0.0, 0.0, 0.0);
  int cycles = 0;
  double y_late = 0.0;
  while (!f.done() && cycles < 2000) {
    pose = Move(pose, f.Step(pose));
    if (pose.x > 1.5 && pose.x < 2.5) y_late = std::max(y_late, std::abs(pose.y - 0.08));
    ++cycles;
  }
  ASSERT_TRUE(f.done()) << pose;
  EXPECT_LT(y_late, 0.01) << pose;
  EXPECT_NEAR(f.lateral_offset(), 0.08, 0.01);
  EXPECT_NEAR(pose.x, 3.0, 0.04);
}

TEST(PathFollower, SinglePointPathOnlyTurns) {
  PathFollower f({}, {{1.0, 1.0}}, kPi / 2, kHalfAxle);
  Pose2 pose(1.0, 1.0, 0.0);
  int cycles = 0;
  while (!f.done() && cycles < 500) {
    pose = Move(pose, f.Step(pose));
    ++cycles;
  }
  ASSERT_TRUE(f.done());
  EXPECT_NEAR(pose.x, 1.0, 1e-9);
  EXPECT_NEAR(pose.theta, kPi / 2, 0.03);
}

}  // namespace
}  // namespace meander::planner
