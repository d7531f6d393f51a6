// The edge pass's axis walls (edge_wall_axes): a straight wall along an axis of the dock's wall
// holds the heading of an estimate whose odometry turns it; a wall off the axes never corrects.
#include "meander/planner/axis_wall_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/localization/particle_filter.hpp"

namespace meander::planner {
namespace {

// The ±90° and ±60° beams of a body at `truth` beside `wall`, exact ranges.
RangeScan ScanOfWall(const Pose2& truth, const localization::WallLine& wall) {
  RangeScan scan;
  for (double b : {kPi / 2, kPi / 3, -kPi / 3, -kPi / 2}) {
    const double r = localization::ExpectedRange(truth, b, wall, 4.0);
    scan.readings.push_back({b, r, r < 4.0});
  }
  return scan;
}

// Drives 6 m along a wall 0.2 m to the left with wheels the filter does not know are unequal
// (2 % differential: by odometry alone the estimate turns 0.13 rad a metre), correcting every
// 10 cycles with the tracker when `correct`; returns the final heading error [rad].
double HeadingErrorAlongWall(double wall_angle, bool correct) {
  const RobotGeometry geometry{};
  localization::ParticleFilterOptions o;
  o.k_odo = 0.006;  // the paper's: the cloud spreads, so that a correction can choose
  Pose2 truth(0.0, 0.0, wall_angle);
  localization::ParticleFilter filter(o, geometry, truth, Rng(3));
  localization::WallLine wall;
  wall.direction = {std::cos(wall_angle), std::sin(wall_angle)};
  wall.point = truth.position() + 0.2 * Eigen::Vector2d(-std::sin(wall_angle), std::cos(wall_angle));
  AxisWallTracker tracker(AxisWallOptions{}, 0.0, WallSide::kLeft);
  const double ds = 0.01;  // [m] a cycle
  for (int step = 1; step <= 600; ++step) {
    truth = Pose2(truth.x + ds * std::cos(truth.theta), truth.y + ds * std::sin(truth.theta), truth.theta);
    filter.Predict(ds * 1.02, ds * 0.98, o.k_odo);  // the estimate turns right
    if (correct && step % 10 == 0)
      if (const auto line = tracker.Update(filter.Estimate(), ScanOfWall(truth, wall), step * ds))
        filter.CorrectRange(tracker.WallSideBeams(ScanOfWall(truth, wall)), *line, filter.step());
  }
  return std::abs(AngleDiff(filter.Estimate().theta, truth.theta));
}

TEST(AxisWallTracker, AWallAlongAnAxisHoldsTheHeadingThatOdometryTurns) {
  const double drifting = HeadingErrorAlongWall(kPi / 2, false);
  const double held = HeadingErrorAlongWall(kPi / 2, true);
  std::printf("heading error after 6 m: %.3f rad by odometry, %.3f rad with the axis wall\n", drifting, held);
  EXPECT_GT(drifting, 0.5);
  EXPECT_LT(held, 0.03);
}

// The estimate starts `heading_error` turned (exact odometry) along a wall on the x axis; the
// heading error after 3 m with the tracker at `tolerance`.
double HeadingErrorAfterATurnedStart(double heading_error, double tolerance) {
  const RobotGeometry geometry{};
  localization::ParticleFilterOptions o;
  o.k_odo = 0.006;
  Pose2 truth(0.0, 0.0, 0.0);
  localization::ParticleFilter filter(o, geometry, Pose2(0.0, 0.0, heading_error), Rng(5));
  localization::WallLine wall;
  wall.point = {0.0, 0.2};
  AxisWallOptions ao;
  ao.heading_tolerance = tolerance;
  AxisWallTracker tracker(ao, 0.0, WallSide::kLeft);
  for (int step = 1; step <= 300; ++step) {
    truth.x += 0.01;
    filter.Predict(0.01, 0.01, o.k_odo);
    if (step % 10 == 0)
      if (const auto line = tracker.Update(filter.Estimate(), ScanOfWall(truth, wall), step * 0.01))
        filter.CorrectRange(tracker.WallSideBeams(ScanOfWall(truth, wall)), *line, filter.step());
  }
  return std::abs(AngleDiff(filter.Estimate().theta, truth.theta));
}

TEST(AxisWallTracker, AHeadingAlreadyOffByMoreThanTheGateAllowsIsStillBroughtBack) {
  // 0.3 rad over the 0.3 m a stretch settles in is 9 cm, beyond the 4 cm gate: gated on the axis
  // line, every stretch restarted before it corrected. Gated on the line as the estimate sees it,
  // the wall brings the heading back.
  const double error = HeadingErrorAfterATurnedStart(0.3, 0.6);
  std::printf("heading error after 3 m from a start 0.3 rad off: %.3f rad\n", error);
  EXPECT_LT(error, 0.05);
}

TEST(AxisWallTracker, AWallOffTheAxesNeverCorrects) {
  // 0.5 rad off the axes: beyond the tolerance, the tracker gives no line.
  AxisWallTracker tracker(AxisWallOptions{}, 0.0, WallSide::kLeft);
  localization::WallLine wall;
  wall.direction = {std::cos(0.5), std::sin(0.5)};
  wall.point = {-0.2 * std::sin(0.5), 0.2 * std::cos(0.5)};
  for (int step = 0; step < 100; ++step) {
    const Pose2 at(0.01 * step * std::cos(0.5), 0.01 * step * std::sin(0.5), 0.5);
    EXPECT_FALSE(tracker.Update(at, ScanOfWall(at, wall), 0.01 * step).has_value()) << step;
  }
}

TEST(AxisWallTracker, AStepInTheWallStartsAStretchThatSettlesFirst) {
  AxisWallOptions o;
  AxisWallTracker tracker(o, 0.0, WallSide::kLeft);
  localization::WallLine near, far;
  near.point = {0.0, 0.2};
  far.point = {0.0, 0.35};  // a cupboard ends: the wall behind is 15 cm further
  int first_line = -1, first_after_step = -1;
  for (int step = 0; step < 200; ++step) {
    const double x = 0.01 * step;
    const Pose2 at(x, 0.0, 0.0);
    const auto line = tracker.Update(at, ScanOfWall(at, x < 1.0 ? near : far), x);
    if (line && first_line < 0) first_line = step;
    if (line && x >= 1.0 && first_after_step < 0) {
      first_after_step = step;
      EXPECT_NEAR(line->point.y(), 0.35, 1e-9);
      EXPECT_NEAR(line->direction.y(), 0.0, 1e-12);
    }
  }
  EXPECT_EQ(first_line, 30);         // settled after 0.3 m
  EXPECT_EQ(first_after_step, 130);  // a new stretch at the step, settled 0.3 m later
}

TEST(AxisWallTracker, AHeadingThatCrossesPiStaysOnItsStretch) {
  // Heading -x along a wall on its left (y = -0.2), the estimate's heading flipping between
  // pi - 0.01 and -pi + 0.01 from one scan to the next: the same axis, one stretch.
  AxisWallTracker tracker(AxisWallOptions{}, 0.0, WallSide::kLeft);
  localization::WallLine wall;
  wall.point = {0.0, -0.2};
  int first_line = -1;
  for (int step = 0; step < 60 && first_line < 0; ++step) {
    const double theta = step % 2 == 0 ? kPi - 0.01 : -kPi + 0.01;
    const Pose2 at(-0.01 * step, 0.0, theta);
    if (tracker.Update(at, ScanOfWall(at, wall), 0.01 * step)) first_line = step;
  }
  EXPECT_EQ(first_line, 30);
}

}  // namespace
}  // namespace meander::planner
