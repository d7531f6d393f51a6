// Spreading a loop closure's correction back along the path (planner/loop_correction.hpp): a
// path bent by a steady heading drift comes out nearly straight once its end is put right; a
// closure that agrees with the path changes nothing; what came after the closing pose moves with it.

#include "meander/planner/loop_correction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::planner {
namespace {

constexpr double kHalfAxle = 0.1545;

// A path of n steps of 1 cm from the origin along x, its heading turning `drift` rad a step.
std::vector<Pose2> DriftingPath(int n, double drift) {
  std::vector<Pose2> path(1, Pose2(0.0, 0.0, 0.0));
  for (int i = 0; i < n; ++i) path.push_back(path.back() * Pose2(0.01, 0.0, drift));
  return path;
}

TEST(SpreadLoopCorrection, AHeadingDriftComesOutStraight) {
  // 5 m with 0.1 rad a metre of drift: the estimate ends 1.2 m off and 0.5 rad turned.
  const std::vector<Pose2> estimated = DriftingPath(500, 0.001);
  const Pose2 truth_end(5.0, 0.0, 0.0);
  ASSERT_GT(estimated.back().DistanceTo(truth_end), 1.0);
  const std::vector<Pose2> corrected = SpreadLoopCorrection(estimated, estimated.size() - 1, truth_end, kHalfAxle);
  ASSERT_EQ(corrected.size(), estimated.size());
  EXPECT_NEAR(corrected.back().x, 5.0, 1e-9);
  EXPECT_NEAR(corrected.back().y, 0.0, 1e-9);
  EXPECT_NEAR(corrected.back().theta, 0.0, 1e-9);
  EXPECT_NEAR(corrected.front().DistanceTo(estimated.front()), 0.0, 1e-12);
  // The truth is the straight line: every pose within 2 cm of it (uncorrected: up to 1.2 m), the
  // headings within 0.01 rad.
  double worst = 0.0, worst_heading = 0.0;
  for (size_t i = 0; i < corrected.size(); ++i) {
    worst = std::max(worst, corrected[i].DistanceTo(Pose2(0.01 * double(i), 0.0, 0.0)));
    worst_heading = std::max(worst_heading, std::abs(corrected[i].theta));
  }
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(worst_heading, 0.01);
}

TEST(SpreadLoopCorrection, AClosureThatAgreesChangesNothing) {
  const std::vector<Pose2> path = DriftingPath(300, 0.004);
  const std::vector<Pose2> corrected = SpreadLoopCorrection(path, 200, path[200], kHalfAxle);
  for (size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR(corrected[i].DistanceTo(path[i]), 0.0, 1e-9) << i;
    EXPECT_NEAR(AngleDiff(corrected[i].theta, path[i].theta), 0.0, 1e-9) << i;
  }
  EXPECT_TRUE(SpreadLoopCorrection({}, 0, Pose2(), kHalfAxle).empty());
}

TEST(SpreadLoopCorrection, ThePosesAfterTheClosingOneMoveWithIt) {
  const std::vector<Pose2> path = DriftingPath(300, 0.002);
  const Pose2 target(path[200].x + 0.3, path[200].y - 0.2, path[200].theta + 0.25);
  const std::vector<Pose2> corrected = SpreadLoopCorrection(path, 200, target, kHalfAxle);
  EXPECT_NEAR(corrected[200].DistanceTo(target), 0.0, 1e-9);
  for (size_t i = 201; i < path.size(); ++i) {
    // The step from the closing pose stays what it was.
    const Pose2 before = path[200].inverse() * path[i], after = corrected[200].inverse() * corrected[i];
    EXPECT_NEAR(std::hypot(after.x - before.x, after.y - before.y), 0.0, 1e-9) << i;
    EXPECT_NEAR(AngleDiff(after.theta, before.theta), 0.0, 1e-9) << i;
  }
}

TEST(SpreadLoopCorrection, ATurnOnTheSpotTakesItsShareOfTheHeading) {
  // 1 m straight, a quarter turn on the spot, 1 m straight: the turn's wheel travel
  // (half_axle x pi/2 = 0.24 m) takes 0.24 / 2.24 of a heading correction.
  std::vector<Pose2> path = DriftingPath(100, 0.0);
  for (int i = 0; i < 10; ++i) path.push_back(path.back() * Pose2(0.0, 0.0, kPi / 20));
  for (int i = 0; i < 100; ++i) path.push_back(path.back() * Pose2(0.01, 0.0, 0.0));
  const Pose2 target(path.back().x, path.back().y, path.back().theta + 0.1);
  const std::vector<Pose2> corrected = SpreadLoopCorrection(path, path.size() - 1, target, kHalfAxle);
  const double total = 2.0 + kHalfAxle * kPi / 2;
  EXPECT_NEAR(AngleDiff(corrected[110].theta, path[110].theta), 0.1 * (1.0 + kHalfAxle * kPi / 2) / total, 1e-6);
  EXPECT_NEAR(AngleDiff(corrected[100].theta, path[100].theta), 0.1 * 1.0 / total, 1e-6);
}

}  // namespace
}  // namespace meander::planner
