// The wall follower in the simulated world: the true body, noisy wheels (§5.2) and noisy range
// beams (§5.3, σ_R = 1 cm). The follower itself sees only scans and the bumper.

#include "meander/planner/wall_follower.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meander/core/angles.hpp"
#include "meander/sim/simulated_robot.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::planner {
namespace {

struct Trace {
  std::vector<Pose2> path;
  int collisions = 0;
};

Trace FollowFor(const world::FloorPlan& plan, const Pose2& start, WallSide side, double metres, uint64_t seed) {
  const world::RangeSensorOptions ro;
  sim::SimulatedRobotOptions so;  // the paper's wheel noise
  sim::SimulatedRobot robot(
      plan, RobotGeometry{}, so, start, seed,
      [&plan, ro](const Pose2& p, Rng& rng) { return world::SimulateRangeScan(plan, p, ro, rng); }, nullptr);
  const RobotGeometry geo;
  WallFollower follower(WallFollowerOptions{}, geo.radius(), geo.half_axle, robot.CycleTime(), side);
  double travelled = 0.0;
  bool bumped = false;
  for (int i = 0; i < 200000 && travelled < metres; ++i) {
    const WheelOdometry odo = robot.Step(follower.Step(robot.ReadRanges(), bumped));
    bumped = robot.Bumped();
    travelled += std::abs(0.5 * (odo.ds_left + odo.ds_right));
  }
  return {robot.true_path(), robot.collisions()};
}

// Distance of a point to the walls of the free rectangle [0, w] x [0, h].
double WallDistance(const Eigen::Vector2d& p, double w, double h) {
  return std::min({p.x(), w - p.x(), p.y(), h - p.y()});
}

TEST(WallFollower, HoldsTheBodyACentimetreOrTwoFromTheWallsAllRoundARoom) {
  const double w = 3.0, h = 2.5;
  const world::FloorPlan plan = world::MakeRectangleRoom(w, h, 2.5, 0.01);
  const double radius = RobotGeometry{}.radius();
  for (uint64_t seed : {1u, 2u, 3u}) {
    // Beside the left wall heading south: the wall is on the right (clockwise round the room).
    // Once round the loop of the centre (radius + clearance from every wall).
    const double d = radius + WallFollowerOptions{}.clearance;
    const Trace t = FollowFor(plan, {0.2, 1.5, -kPi / 2}, WallSide::kRight, 2 * (w + h - 4 * d), seed);
    // Along the straight stretches (the middle of each wall): the rim's clearance.
    double sum = 0.0, worst = 0.0;
    int n = 0;
    bool seen[4] = {false, false, false, false};
    for (const Pose2& p : t.path) {
      const Eigen::Vector2d q = p.position();
      const double cx = std::min(q.x(), w - q.x()), cy = std::min(q.y(), h - q.y());
      if (cx > 0.6 && cy > 0.6) continue;  // not beside a wall
      if (cx < 0.6 && cy < 0.6) continue;  // a corner
      const double gap = WallDistance(q, w, h) - radius;
      sum += gap;
      worst = std::max(worst, gap);
      ++n;
      seen[q.x() < 0.6 ? 0 : q.x() > w - 0.6 ? 1 : q.y() < 0.6 ? 2 : 3] = true;
    }
    ASSERT_GT(n, 100);
    EXPECT_TRUE(seen[0] && seen[1] && seen[2] && seen[3]) << "seed " << seed << ": not all four walls followed";
    EXPECT_GT(sum / n, 0.003) << "seed " << seed;
    // Measured: 1.1-1.3 cm (1.5-1.7 cm while the followed wall itself put the body in the corner zone).
    EXPECT_LT(sum / n, 0.015) << "seed " << seed;
    EXPECT_LT(worst, 0.08) << "seed " << seed;
    EXPECT_LE(t.collisions, 3) << "seed " << seed;
    // Once round: back near the start (the corners' turns on the spot cut the loop a little).
    EXPECT_LT((t.path.back().position() - Eigen::Vector2d(0.2, 1.5)).norm(), 0.4) << "seed " << seed;
    std::printf("seed %d: mean clearance %.4f m, worst %.4f m, %d collisions, end %.3f m from the start\n", int(seed),
                sum / n, worst, t.collisions, (t.path.back().position() - Eigen::Vector2d(0.2, 1.5)).norm());
  }
}

TEST(WallFollower, GoesRoundTheDoorFrameIntoTheNextRoom) {
  // Two 3 m x 2.5 m rooms, a 0.1 m wall between them with a 0.8 m door (y in [0.85, 1.65]).
  world::FloorPlan plan = world::MakeRectangleRoom(6.1, 2.5, 2.5, 0.02);
  world::SetCellsInRect(plan, {3.0, 0.0}, {3.1, 2.5}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {3.0, 0.85}, {3.1, 1.65}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  for (uint64_t seed : {1u, 2u}) {
    // Along the left room's bottom wall toward the dividing wall, wall on the right.
    const Trace t = FollowFor(plan, {1.0, 0.2, 0.0}, WallSide::kRight, 8.0, seed);
    double max_x = 0.0;
    for (const Pose2& p : t.path) max_x = std::max(max_x, p.x);
    // Right-hand following turns left at the dividing wall, up to the door, round its frame and
    // on along the wall's other face in the right room.
    EXPECT_GT(max_x, 3.4) << "seed " << seed;
    EXPECT_LE(t.collisions, 3) << "seed " << seed;
  }
}

// A scan of a straight wall on the left at distance d, parallel to the heading, nothing else.
RangeScan WallOnTheLeft(double d) {
  RangeScan s;
  for (double deg : {0.0, 30.0, 60.0, 90.0, 180.0, -90.0, -60.0, -30.0}) {
    const double b = DegToRad(deg);
    const bool hit = std::sin(b) > 0.1 && d / std::sin(b) <= 1.0;
    s.readings.push_back({b, hit ? d / std::sin(b) : 0.0, hit});
  }
  return s;
}

TEST(WallFollower, ABumpReversesAndABumpWhileReversingTurnsAwayInstead) {
  const RobotGeometry geo;
  WallFollower f(WallFollowerOptions{}, geo.radius(), geo.half_axle, 0.1, WallSide::kLeft);
  const RangeScan scan = WallOnTheLeft(geo.radius() + 0.005);
  const control::WheelCommand on = f.Step(scan, false);
  EXPECT_GT(on.v_left + on.v_right, 0.0);  // following: forward
  const control::WheelCommand back = f.Step(scan, true);
  EXPECT_EQ(f.mode(), WallFollowMode::kBackOff);
  EXPECT_LT(back.v_left, 0.0);
  EXPECT_LT(back.v_right, 0.0);
  // Something behind too (wedged between a wall and a chair leg): reversing again would bump
  // again and again; it turns on the spot, away from the wall (right), instead.
  const control::WheelCommand turn = f.Step(scan, true);
  EXPECT_EQ(f.mode(), WallFollowMode::kBumpTurn);
  EXPECT_NEAR(turn.v_left + turn.v_right, 0.0, 1e-12);
  EXPECT_GT(turn.v_left, 0.0);
}

TEST(WallFollower, ABodyGrazingACupboardFrontGetsFreeInsteadOfBumpingOnTheSpot) {
  // A low cupboard (a TV sideboard) against the top wall of a room, followed on the left, the
  // body starting within a millimetre of its front and heading a little toward it: the first
  // bump comes at once. Measured before the fix (apartment_a, seed 3, and here 1 start in 40): the
  // body alternated between reversing (which, turned away, leads into the front) and turning
  // (the wheels' noise moves it a hair into what it grazes), bumping every cycle on the spot.
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.6, 2.5, 0.02);
  world::SetCellsInRect(plan, {0.9, 3.14}, {2.7, 3.6}, world::CellClass::kOccupied);
  world::RebuildSpans(plan);
  const RobotGeometry geo;
  int worst = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    sim::SimulatedRobot robot(
        plan, geo, sim::SimulatedRobotOptions{}, {2.3, 2.972 + 0.0001 * double(seed % 5), 0.03 * double(seed % 4)},
        seed, [&plan](const Pose2& p, Rng& rng) { return world::SimulateRangeScan(plan, p, {}, rng); }, nullptr);
    WallFollower follower(WallFollowerOptions{}, geo.radius(), geo.half_axle, robot.CycleTime(), WallSide::kLeft);
    bool bumped = false;
    double travelled = 0.0;
    int bumps = 0;
    for (int i = 0; i < 3000 && travelled < 1.5; ++i) {
      const WheelOdometry odo = robot.Step(follower.Step(robot.ReadRanges(), bumped));
      bumped = robot.Bumped();
      bumps += bumped;
      travelled += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    }
    worst = std::max(worst, bumps);
    // Round the cupboard's end and up along its side: past its end, beside its side face.
    const Pose2 end = robot.true_path().back();
    EXPECT_GT(end.x, 2.75) << "seed " << seed << ": " << bumps << " bumps";
    EXPECT_GT(end.y, 3.2) << "seed " << seed << ": " << bumps << " bumps";
  }
  EXPECT_LE(worst, 3);
}

TEST(WallFollower, ABypassHoldsTheBodyFurtherOffForItsLengthThenCloseAgain) {
  // Along the bottom wall of a long room, wall on the right; after 0.5 m a bypass of 0.15 m for
  // 1 m (what the edge pass does after backing out of a wedge).
  const world::FloorPlan plan = world::MakeRectangleRoom(6.0, 2.0, 2.5, 0.01);
  const RobotGeometry geo;
  const double opts_clearance = WallFollowerOptions{}.clearance;
  for (uint64_t seed : {1u, 2u, 3u}) {
    sim::SimulatedRobot robot(
        plan, geo, sim::SimulatedRobotOptions{}, {0.6, geo.radius() + opts_clearance, 0.0}, seed,
        [&plan](const Pose2& p, Rng& rng) { return world::SimulateRangeScan(plan, p, {}, rng); }, nullptr);
    WallFollower follower(WallFollowerOptions{}, geo.radius(), geo.half_axle, robot.CycleTime(), WallSide::kRight);
    bool bumped = false, bypassed = false;
    double travelled = 0.0;
    double off_sum = 0.0, after_sum = 0.0;
    int off_n = 0, after_n = 0;
    for (int i = 0; i < 20000 && travelled < 3.2; ++i) {
      if (!bypassed && travelled > 0.5) {
        follower.Bypass(0.15, 1.0);
        bypassed = true;
      }
      const WheelOdometry odo = robot.Step(follower.Step(robot.ReadRanges(), bumped));
      bumped = robot.Bumped();
      travelled += std::abs(0.5 * (odo.ds_left + odo.ds_right));
      const double gap = robot.true_path().back().y - geo.radius();
      if (travelled > 1.0 && travelled < 1.5) off_sum += gap, ++off_n;  // settled, within the bypass
      if (travelled > 2.6) after_sum += gap, ++after_n;                 // well after it
    }
    ASSERT_GT(off_n, 10);
    ASSERT_GT(after_n, 10);
    EXPECT_NEAR(off_sum / off_n, opts_clearance + 0.15, 0.03) << "seed " << seed;
    EXPECT_LT(after_sum / after_n, 0.03) << "seed " << seed;
  }
}

TEST(WallFollower, RoundsABedsCornerIntoTheStripBehindADiagonalGapToAWardrobe) {
  // The family apartment's master bedroom (y - 6): a wardrobe against the left wall ends 0.2 m
  // below the bed's foot corner, 0.3 m to its left; the 0.36 m diagonal between the two corners
  // is the only way into the 0.9 m strip between the bed and the wall. Rounding one corner the
  // body passes the other with 2.5 cm to spare. Measured before the fix: 0 of 30 starts with the
  // wall on the right got in, 4 of 30 with it on the left (the look straight ahead saw the other
  // corner and turned away; the strip, 1.4 m^2, was never cleaned).
  world::FloorPlan plan = world::MakeRectangleRoom(3.6, 3.6, 2.5, 0.02);
  world::SetCellsInRect(plan, {0.0, 0.2}, {0.6, 1.4}, world::CellClass::kOccupied);   // wardrobe
  world::SetCellsInRect(plan, {0.9, 1.6}, {2.7, 3.6}, world::CellClass::kOccupied);   // bed
  world::SetCellsInRect(plan, {0.4, 3.2}, {0.85, 3.6}, world::CellClass::kOccupied);  // nightstand
  world::RebuildSpans(plan);
  const double d = RobotGeometry{}.radius() + 0.007;
  for (const WallSide side : {WallSide::kRight, WallSide::kLeft}) {
    // Right: along the bed's foot toward the wardrobe; left: up along the wardrobe's front.
    const Pose2 start = side == WallSide::kRight ? Pose2{2.0, 1.6 - d, kPi} : Pose2{0.6 + d, 0.8, kPi / 2};
    int entered = 0, worst_collisions = 0;
    for (uint64_t seed = 1; seed <= 30; ++seed) {
      const Trace t = FollowFor(plan, start, side, 4.0, seed);
      bool in_strip = false;
      for (const Pose2& p : t.path) in_strip = in_strip || (p.x < 0.9 && p.y > 3.0);
      entered += in_strip;
      worst_collisions = std::max(worst_collisions, t.collisions);
    }
    // Measured with the fix: 27 and 25 of 30; with the corner zone blind to the followed wall
    // (the body 4 mm nearer it), 24 and 25.
    std::printf("wall on the %s: %d of 30 starts into the strip, at most %d collisions\n",
                side == WallSide::kRight ? "right" : "left", entered, worst_collisions);
    EXPECT_GE(entered, 22) << (side == WallSide::kRight ? "wall on the right" : "wall on the left");
    EXPECT_LE(worst_collisions, 6);
  }
}

TEST(WallFollower, RoundsBothCornersOfAThinDoorFrameIntoTheNextRoom) {
  // A 0.1 m wall with a 0.8 m door, followed on the left toward the door: round the frame's near
  // corner, then (the arc round it now blocked by the wall's other face, straight on free) its
  // far corner, and on along the wall's other face. Measured with the arc look but without the
  // straight-on step: 1 of 30 starts turned away at the frame and went back into the first room.
  world::FloorPlan plan = world::MakeRectangleRoom(4.8, 4.8, 2.5, 0.02);
  world::SetCellsInRect(plan, {0.0, 3.6}, {4.8, 3.7}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {3.6, 3.6}, {4.4, 3.7}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const Trace t = FollowFor(plan, {3.0, 3.6 - RobotGeometry{}.radius() - 0.007, 0.0}, WallSide::kLeft, 3.0, seed);
    const Pose2 end = t.path.back();
    EXPECT_GT(end.y, 3.75) << "seed " << seed << ": not through the door";
    EXPECT_LT(end.x, 3.0) << "seed " << seed << ": not along the wall's other face";
    EXPECT_LE(t.collisions, 5) << "seed " << seed;
  }
}

TEST(WallFollower, AnObstacleAheadTurnsAwayFromTheWallOnTheSpot) {
  const RobotGeometry geo;
  WallFollower f(WallFollowerOptions{}, geo.radius(), geo.half_axle, 0.1, WallSide::kRight);
  RangeScan s;
  // A wall ahead 2 cm from the front, the followed wall on the right.
  const double d = geo.radius() + 0.005;
  for (double deg : {0.0, 30.0, 60.0, 90.0, 180.0, -90.0, -60.0, -30.0}) {
    const double b = DegToRad(deg);
    double r = 2.0;
    if (std::cos(b) > 0.1) r = std::min(r, (geo.radius() + 0.02) / std::cos(b));
    if (std::sin(b) < -0.1) r = std::min(r, d / -std::sin(b));
    s.readings.push_back({b, r, r <= 1.0});
  }
  const control::WheelCommand c = f.Step(s, false);
  EXPECT_EQ(f.mode(), WallFollowMode::kInnerCorner);
  EXPECT_NEAR(c.v_left + c.v_right, 0.0, 1e-12);
  EXPECT_LT(c.v_left, 0.0);  // wall on the right: turn left
}

}  // namespace
}  // namespace meander::planner

