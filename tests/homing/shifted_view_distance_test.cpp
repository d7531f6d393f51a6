// The shifted view distance (homing/shifted_view_distance.hpp): a turn on the spot is a cyclic
// shift it finds to a fraction of a column; a step away from a place makes the distance grow.

#include "meander/homing/shifted_view_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/circular_room.hpp"

namespace meander::homing {
namespace {

using testing::CircularRoom;

TEST(ShiftedViewDistance, ATurnOnTheSpotIsFoundAsItsCompass) {
  const CircularRoom room(2.0, 7);
  const Pose2 here(0.3, -0.2, 0.4);
  const Panorama snapshot = room.Render(here, 360, 30);
  // A fraction of a column leaves the texture's sampling behind: less than half of what a
  // step of 0.1 m away does.
  const double step_away =
      ShiftedViewDistance(snapshot, room.Render(Pose2(here.x + 0.1, here.y, here.theta), 360, 30), 8).distance;
  for (double turn_deg : {-5.6, -2.0, 0.0, 3.3, 6.5}) {
    const Panorama current = room.Render(Pose2(here.x, here.y, here.theta + DegToRad(turn_deg)), 360, 30);
    const ShiftedDistance d = ShiftedViewDistance(snapshot, current, 8);
    // compass = θ_snapshot − θ_current, to a third of a column.
    EXPECT_NEAR(d.compass, -DegToRad(turn_deg), DegToRad(0.35)) << turn_deg;
    EXPECT_LT(d.distance, 0.5 * step_away) << turn_deg;
  }
}

TEST(ShiftedViewDistance, GrowsWithTheStepAwayFromThePlace) {
  const CircularRoom room(2.0, 7);
  const Panorama snapshot = room.Render(Pose2(0.0, 0.0, 0.0), 360, 30);
  double before = ShiftedViewDistance(snapshot, snapshot, 8).distance;
  EXPECT_DOUBLE_EQ(before, 0.0);
  for (double step : {0.02, 0.1, 0.3}) {
    const double d = ShiftedViewDistance(snapshot, room.Render(Pose2(step, 0.0, 0.0), 360, 30), 8).distance;
    EXPECT_GT(d, before) << step;
    before = d;
  }
  EXPECT_TRUE(std::isinf(ShiftedViewDistance(snapshot, Panorama(180, 30), 8).distance));
  EXPECT_TRUE(std::isinf(ShiftedViewDistance(Panorama{}, Panorama{}, 8).distance));
}

}  // namespace
}  // namespace meander::homing
