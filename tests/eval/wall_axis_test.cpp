#include "meander/occupancy/wall_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/eval/coverage.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

// A plan's grid and blocked mask, as ChooseDock builds them.
struct PlanFields {
  occupancy::GridGeometry g;
  std::vector<uint8_t> blocked;
};

PlanFields Fields(const world::FloorPlan& plan) {
  PlanFields f;
  f.g = ToOccupancyGeometry(plan.grid);
  f.blocked.resize(f.g.size());
  for (size_t i = 0; i < f.blocked.size(); ++i) f.blocked[i] = plan.BlocksBelow(i, 0.1);
  return f;
}

// Two rooms, 6 m x 4 m and 3 m x 2.5 m, joined along a wall, drawn at `deg` to the grid.
world::FloorPlan TurnedRooms(double deg, double resolution) {
  const int n = int(std::ceil(12.0 / resolution));
  world::FloorPlan plan = world::MakeEmptyPlan(world::GridGeometry{n, n, resolution, -2.0, -2.0},
                                               world::CellClass::kOccupied);
  const double a = DegToRad(deg);
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const Eigen::Vector2d o = Eigen::Vector2d(4.0, 4.0) - 3.0 * u - 3.0 * v;  // the rooms round the grid's middle
  world::SetCellsInPolygon(plan, {o, o + 6.0 * u, o + 6.0 * u + 4.0 * v, o + 4.0 * v}, world::CellClass::kFree);
  const Eigen::Vector2d o2 = o + 4.1 * v + 1.0 * u;
  world::SetCellsInPolygon(plan, {o2, o2 + 3.0 * u, o2 + 3.0 * u + 2.5 * v, o2 + 2.5 * v}, world::CellClass::kFree);
  const Eigen::Vector2d d = o + 3.95 * v + 1.5 * u;  // the door, 0.8 m
  world::SetCellsInPolygon(plan, {d, d + 0.8 * u, d + 0.8 * u + 0.3 * v, d + 0.3 * v}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  return plan;
}

double QuarterError(double a, double b) {
  const double d = std::fmod(std::abs(AngleDiff(4.0 * a, 4.0 * b)), 2.0 * kPi) / 4.0;
  return std::min(d, 0.5 * kPi - d);
}

// Walls drawn at an angle to the grid are stair-stepped. The clearance gradient's vote used
// before was up to 1.5 degrees off them (rooms at 81 degrees: no clear peak at all), and a first
// lane along a 5 m wall then ran 12 cm into it or away from it. Now the direction is within
// 0.06 degrees at any turn, on fine and coarse grids.
TEST(WallAxis, TheDirectionOfWallsDrawnAtAnyAngleIsFoundWithinSixHundredthsOfADegree) {
  for (const double res : {0.02, 0.05})
    for (const double deg : {3.0, 17.0, 20.0, 33.0, 45.0, 62.0, 81.0}) {
      const PlanFields f = Fields(TurnedRooms(deg, res));
      const std::optional<double> axis = occupancy::DominantWallDirection(f.g, f.blocked);
      ASSERT_TRUE(axis.has_value()) << deg << " deg";
      EXPECT_LT(QuarterError(*axis, DegToRad(deg)), DegToRad(0.06)) << deg << " deg at " << res << " m: " << RadToDeg(*axis);
    }
}

// In the grid's axes the walls' faces are exact, and so is the direction: 0, not a step near it.
TEST(WallAxis, WallsInTheGridsAxesGiveExactlyZero) {
  const PlanFields f = Fields(TurnedRooms(0.0, 0.05));
  const std::optional<double> axis = occupancy::DominantWallDirection(f.g, f.blocked);
  ASSERT_TRUE(axis.has_value());
  EXPECT_EQ(*axis, 0.0);
}

}  // namespace
}  // namespace meander::eval
