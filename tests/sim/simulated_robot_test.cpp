#include "meander/sim/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/sim/collision.hpp"
#include "meander/sim/noise_model_homing.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::sim {
namespace {

SimulatedRobotOptions NoNoise() {
  SimulatedRobotOptions o;
  o.noise.eta_left = o.noise.eta_right = o.noise.epsilon = 0.0;
  return o;
}

TEST(SimulatedRobot, WithoutNoiseTheTruePoseFollowsTheCommandsExactly) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.05);
  SimulatedRobot robot(plan, RobotGeometry{}, NoNoise(), {1.0, 1.0, 0.0}, 7, nullptr, nullptr);
  for (int i = 0; i < 10; ++i) {
    const WheelOdometry odo = robot.Step({0.1, 0.1});
    EXPECT_DOUBLE_EQ(odo.ds_left, 0.01);
    EXPECT_NEAR(odo.stamp, 0.1 * (i + 1), 1e-12);
  }
  EXPECT_NEAR(robot.true_pose().x, 1.1, 1e-12);
  EXPECT_NEAR(robot.true_pose().y, 1.0, 1e-12);
  EXPECT_NEAR(robot.Now(), 1.0, 1e-12);
  EXPECT_EQ(robot.true_path().size(), 11u);
  EXPECT_EQ(robot.collisions(), 0);
}

TEST(SimulatedRobot, SystematicErrorCurvesTheTruePathButNotTheOdometry) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.05);
  SimulatedRobotOptions o = NoNoise();
  o.noise.eta_left = -0.025;
  o.noise.eta_right = 0.025;
  SimulatedRobot robot(plan, RobotGeometry{}, o, {1.0, 1.0, 0.0}, 7, nullptr, nullptr);
  double sum_l = 0, sum_r = 0;
  for (int i = 0; i < 100; ++i) {
    const WheelOdometry odo = robot.Step({0.1, 0.1});
    sum_l += odo.ds_left;
    sum_r += odo.ds_right;
  }
  EXPECT_NEAR(sum_l, 1.0, 1e-9);
  EXPECT_NEAR(sum_r, 1.0, 1e-9);
  // Right wheel faster: the robot turns left by (0.05 * 1 m) / axle.
  EXPECT_NEAR(robot.true_pose().theta, 0.05 / RobotGeometry{}.axle(), 1e-9);
  EXPECT_GT(robot.true_pose().y, 1.0);
}

TEST(SimulatedRobot, CollisionStopsTheRobotAndIsCounted) {
  const world::FloorPlan plan = world::MakeRectangleRoom(2.0, 2.0, 2.5, 0.05);
  // Heading for the wall at x = 2 from 0.5 m away: the body (radius 0.165) must stop before it.
  SimulatedRobot robot(plan, RobotGeometry{}, NoNoise(), {1.5, 1.0, 0.0}, 7, nullptr, nullptr);
  int bumps = 0;
  for (int i = 0; i < 100; ++i) {
    robot.Step({0.1, 0.1});
    if (robot.Bumped()) ++bumps;
    ASSERT_LE(robot.true_pose().x + RobotGeometry{}.radius(), 2.0 + 1e-9) << "passed into the wall";
  }
  EXPECT_GT(bumps, 0);
  EXPECT_EQ(robot.collisions(), bumps);
  EXPECT_NEAR(robot.true_pose().x, 2.0 - 0.165, 0.011);
  // Backing off works again.
  robot.Step({-0.1, -0.1});
  EXPECT_FALSE(robot.Bumped());
}

TEST(SimulatedRobot, TableTopsDoNotBlockButLegsDo) {
  world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.02);
  world::AddTable(plan, "table", {1.0, 1.0}, {2.0, 2.0}, 0.72, 0.03, 0.06);
  EXPECT_FALSE(DiskCollides(plan, {1.5, 1.5}, 0.165, 0.1));  // under the top
  EXPECT_TRUE(DiskCollides(plan, {1.1, 1.1}, 0.165, 0.1));   // a leg inside the disk
  EXPECT_TRUE(DiskCollides(plan, {0.1, 1.5}, 0.165, 0.1));   // the wall
}

TEST(SimulatedRobot, SameSeedSameTruePath) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.05);
  SimulatedRobot a(plan, RobotGeometry{}, SimulatedRobotOptions{}, {1.0, 1.0, 0.0}, 3, nullptr, nullptr);
  SimulatedRobot b(plan, RobotGeometry{}, SimulatedRobotOptions{}, {1.0, 1.0, 0.0}, 3, nullptr, nullptr);
  SimulatedRobot c(plan, RobotGeometry{}, SimulatedRobotOptions{}, {1.0, 1.0, 0.0}, 4, nullptr, nullptr);
  for (int i = 0; i < 50; ++i) {
    a.Step({0.1, 0.1});
    b.Step({0.1, 0.1});
    c.Step({0.1, 0.1});
  }
  EXPECT_EQ(a.true_pose().x, b.true_pose().x);
  EXPECT_EQ(a.true_pose().theta, b.true_pose().theta);
  EXPECT_NE(a.true_pose().theta, c.true_pose().theta);
}

TEST(NoiseModelHoming, MeasuresTheTrueAnglesWithVonMisesNoise) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.05);
  SimulatedRobot robot(plan, RobotGeometry{}, NoNoise(), {1.0, 1.0, 0.3}, 7, nullptr, nullptr);
  const homing::View snapshot = robot.CaptureView();
  for (int i = 0; i < 10; ++i) robot.Step({0.1, 0.1});
  for (int i = 0; i < 5; ++i) robot.Step({-0.1, 0.1});
  const homing::View current = robot.CaptureView();
  EXPECT_NE(snapshot.capture_id, current.capture_id);
  EXPECT_EQ(current.image, nullptr);
  const Pose2 s = robot.captures().Get(snapshot.capture_id).true_pose;
  const Pose2 c = robot.captures().Get(current.capture_id).true_pose;
  const homing::HomingMeasurement truth = TrueHoming(s, c);
  EXPECT_NEAR(truth.compass, AngleDiff(s.theta, c.theta), 1e-12);

  NoiseModelHoming homing(robot.captures(), {}, Rng::ForPurpose(1, "homing_noise"));
  double sum_sin_h = 0, sum_cos_h = 0, sum_sq_c = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const homing::HomingMeasurement m = homing.Home(snapshot, current, std::nullopt);
    ASSERT_TRUE(m.valid);
    sum_sin_h += std::sin(m.home_angle - truth.home_angle);
    sum_cos_h += std::cos(m.home_angle - truth.home_angle);
    sum_sq_c += std::pow(AngleDiff(m.compass, truth.compass), 2);
  }
  EXPECT_NEAR(std::atan2(sum_sin_h, sum_cos_h), 0.0, 0.01);  // unbiased
  EXPECT_NEAR(std::sqrt(sum_sq_c / n), 0.1, 0.005);         // sigma = 1/sqrt(kappa) = 0.1
}

}  // namespace
}  // namespace meander::sim
