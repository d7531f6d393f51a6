// Getting out from under a chair in the simulated world: the true body among four legs 0.34 m
// apart (5 mm to spare each side of a 0.33 m body), the paper's noisy wheels (§5.2). The escape
// sees only its bumper and its estimate.

#include "meander/planner/wedge_escape.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/sim/simulated_robot.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::planner {
namespace {

// A 3 m x 3 m room with a chair in its middle: 0.45 m square, legs 0.035 m inset 0.02 m (the
// shipped plans' chairs), the seat above the body.
constexpr double kLo = 1.275, kHi = 1.725;

world::FloorPlan RoomWithAChair() {
  world::FloorPlan plan = world::MakeRectangleRoom(3.0, 3.0, 2.5, 0.005);
  world::AddTable(plan, "chair", {kLo, kLo}, {kHi, kHi}, 0.46, 0.04, 0.035, 0.02);
  return plan;
}

// Whether the body (radius r) is clear of the chair's square.
bool ClearOfTheChair(const Eigen::Vector2d& p, double r) {
  const double dx = std::max({kLo - p.x(), 0.0, p.x() - kHi}), dy = std::max({kLo - p.y(), 0.0, p.y() - kHi});
  return std::hypot(dx, dy) > r;
}

struct EscapeOutcome {
  bool reported_out = false;
  bool truly_out = false;
  int collisions = 0;
};

EscapeOutcome EscapeFromUnderTheChair(const world::FloorPlan& plan, const WedgeEscapeOptions& o, uint64_t seed,
                                      bool wheel_noise = true, const Eigen::Vector2d& offset = {0.0, 0.0}) {
  // Under the chair's centre (or offset from it), heading somewhere between two gaps
  // (seed-dependent).
  const Pose2 start(1.5 + offset.x() + 0.01 * std::sin(double(seed)), 1.5 + offset.y(), 0.3 + 0.7 * double(seed % 5));
  sim::SimulatedRobotOptions so;  // the paper's wheel noise, unless told otherwise
  if (!wheel_noise) so.noise.eta_left = so.noise.eta_right = so.noise.epsilon = 0.0;
  const world::RangeSensorOptions ro;
  sim::SimulatedRobot robot(
      plan, RobotGeometry{}, so, start, seed,
      [&plan, ro](const Pose2& p, Rng& rng) { return world::SimulateRangeScan(plan, p, ro, rng); }, nullptr);
  localization::ParticleFilter filter(localization::ParticleFilterOptions{}, RobotGeometry{}, start, Rng(seed));
  EscapeOutcome out;
  out.reported_out =
      EscapeWedge(o, robot, filter, RobotGeometry{}.half_axle, [](const WheelOdometry&, bool) {}, [] { return false; });
  out.truly_out = ClearOfTheChair(robot.true_pose().position(), RobotGeometry{}.radius());
  out.collisions = robot.collisions();
  return out;
}

TEST(EscapeWedge, GetsTheBodyOutFromUnderAChairOverManySeeds) {
  const world::FloorPlan plan = RoomWithAChair();
  int reported = 0, out = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const EscapeOutcome r = EscapeFromUnderTheChair(plan, WedgeEscapeOptions{}, seed);
    reported += r.reported_out;
    out += r.truly_out;
    // Reported out means out: a drive of 0.4 m without a bump cannot end under the chair.
    if (r.reported_out) {
      EXPECT_TRUE(r.truly_out) << "seed " << seed;
    }
    EXPECT_GT(r.collisions, 0) << "seed " << seed;  // the legs were really in the way
  }
  // Measured: 17 of 20 (48 tries from wherever the last bumped, the turns to within 0.05 rad: 2).
  EXPECT_GE(out, 15) << "of 20 seeds";
  EXPECT_EQ(reported, out);
}

// Wheels that move exactly as commanded (`meander clean --localization perfect`): no noise shifts
// the body between tries; the bumps, which stop a drive within a cycle, do. Measured: out in 20
// of 20.
TEST(EscapeWedge, GetsOutFromUnderAChairWithWheelsWithoutNoise) {
  const world::FloorPlan plan = RoomWithAChair();
  int out = 0, reported = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const EscapeOutcome r = EscapeFromUnderTheChair(plan, WedgeEscapeOptions{}, seed, false);
    out += r.truly_out;
    reported += r.reported_out;
  }
  EXPECT_GE(out, 15) << "of 20 seeds";
  EXPECT_EQ(reported, out);
}

// Off the middle, toward a leg, with wheels without noise: where the family apartment's perfect
// run, seed 1 (session 29), spent 150 tries and 12 simulated minutes under a child's chair, 0.1 m
// from its centre, without getting out. No straight drive from there passes a gap, and every try
// drove back to where it began.
TEST(EscapeWedge, GetsOutFromOffTheMiddleOfTheCageWithWheelsWithoutNoise) {
  const world::FloorPlan plan = RoomWithAChair();
  int out = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const Eigen::Vector2d offset = 0.07 * Eigen::Vector2d(std::cos(0.9 * double(seed)), std::sin(0.9 * double(seed)));
    out += EscapeFromUnderTheChair(plan, WedgeEscapeOptions{}, seed, false, offset).truly_out;
  }
  EXPECT_GE(out, 15) << "of 20 seeds";
}

// The escape before session 20: eight headings, out after 0.05 m without a bump. Under a chair
// that is no evidence of anything: it reports the body out while it is still under the chair.
TEST(EscapeWedge, AShortRunWithoutABumpIsNoEvidenceOfBeingOut) {
  const world::FloorPlan plan = RoomWithAChair();
  WedgeEscapeOptions old;
  old.tries = 8;
  old.run = 0.05;
  int fooled = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const EscapeOutcome r = EscapeFromUnderTheChair(plan, old, seed);
    fooled += r.reported_out && !r.truly_out;
  }
  EXPECT_GE(fooled, 15) << "of 20 seeds";
}

}  // namespace
}  // namespace meander::planner
