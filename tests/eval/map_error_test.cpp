// The belief map against the plan (eval/map_error): a map drawn right scores what it should, a
// wall drawn twice or off its place shows in the far share, a wall not drawn in the found share.

#include "meander/eval/map_error.hpp"

#include <gtest/gtest.h>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

using occupancy::CellState;

// A 4 m x 3 m room with a 1 m x 0.5 m box in it, plan at 2 cm.
world::FloorPlan Room() {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  world::AddBox(plan, "box", {2.5, 1.0}, {3.5, 1.5}, 0.5);
  return plan;
}

// The robot's 5 cm map: free inside the room, `wall` cells occupied.
occupancy::OccupancyGrid2D Belief(const std::function<bool(const Eigen::Vector2d&)>& wall) {
  occupancy::OccupancyGrid2D b;
  b.geometry.resolution = 0.05;
  b.geometry.origin_x = -0.5;
  b.geometry.origin_y = -0.5;
  b.geometry.width = 100;
  b.geometry.height = 80;
  b.cells.assign(b.geometry.size(), CellState::kUnknown);
  for (size_t i = 0; i < b.geometry.size(); ++i) {
    const Eigen::Vector2d p = b.geometry.CellCenter(i);
    if (wall(p)) b.cells[i] = CellState::kOccupied;
    else if (p.x() > 0 && p.x() < 4 && p.y() > 0 && p.y() < 3) b.cells[i] = CellState::kFree;
  }
  return b;
}

// The cells the beams would mark: the first belief cell beyond each wall face and the box's rim.
bool TrueWall(const Eigen::Vector2d& p) {
  const bool outer = (p.x() > -0.05 && p.x() < 0.0) || (p.x() > 4.0 && p.x() < 4.05) || (p.y() > -0.05 && p.y() < 0.0) ||
                     (p.y() > 3.0 && p.y() < 3.05);
  const bool in_outer_ring = p.x() > -0.05 && p.x() < 4.05 && p.y() > -0.05 && p.y() < 3.05;
  const bool box_rim = p.x() > 2.5 && p.x() < 3.5 && p.y() > 1.0 && p.y() < 1.5 &&
                       !(p.x() > 2.55 && p.x() < 3.45 && p.y() > 1.05 && p.y() < 1.45);
  return (outer && in_outer_ring) || box_rim;
}

TEST(MapError, AMapDrawnRightFindsTheBoundaryAndHasNoFarWalls) {
  const world::FloorPlan plan = Room();
  const CleanableFloor floor = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
  const MapErrorReport r = EvaluateMapError(plan, floor, Belief(TrueWall));
  EXPECT_GT(r.true_boundary_cells, 600);  // 14 m of walls and 3 m of box at 2 cm
  EXPECT_GT(r.found_share, 0.99);
  EXPECT_GT(r.belief_occupied_cells, 300);
  EXPECT_EQ(r.far_share, 0.0);
  EXPECT_LT(r.mean_offset_m, 0.05);
}

TEST(MapError, AWallDrawnTwiceShowsAsFarWalls) {
  // The right wall a second time, 0.3 m inside the room (the estimate off by a hand's breadth on
  // the second pass): 60 cells more in the map, all but the 3 at each end (within 0.15 m of the
  // walls across) far from any obstacle; the boundary is all found.
  const world::FloorPlan plan = Room();
  const CleanableFloor floor = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
  const MapErrorReport right = EvaluateMapError(plan, floor, Belief(TrueWall));
  const MapErrorReport doubled = EvaluateMapError(plan, floor, Belief([](const Eigen::Vector2d& p) {
    return TrueWall(p) || (p.x() > 3.7 && p.x() < 3.75 && p.y() > 0.0 && p.y() < 3.0);
  }));
  EXPECT_GT(doubled.found_share, 0.99);
  EXPECT_EQ(doubled.belief_occupied_cells, right.belief_occupied_cells + 60);
  EXPECT_NEAR(doubled.far_share, 54.0 / doubled.belief_occupied_cells, 1e-9);
  EXPECT_GT(doubled.p95_offset_m, 0.15);
}

TEST(MapError, AWallDrawnOffItsPlaceIsMissedAndFar) {
  // The box drawn 1.2 m to the left of where it stands: its 3 m of boundary missed (of the
  // room's 17 m), every cell of its rim in the map far from any obstacle.
  const world::FloorPlan plan = Room();
  const CleanableFloor floor = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
  auto box_moved = [](const Eigen::Vector2d& p) {
    return p.x() > 1.0 && p.x() < 2.5 && p.y() > 0.9 && p.y() < 1.6 && TrueWall(p + Eigen::Vector2d(1.2, 0.0));
  };
  auto outer_wall = [](const Eigen::Vector2d& p) {
    return TrueWall(p) && (p.x() < 0.0 || p.x() > 4.0 || p.y() < 0.0 || p.y() > 3.0);
  };
  const occupancy::OccupancyGrid2D belief = Belief([&](const Eigen::Vector2d& p) { return box_moved(p) || outer_wall(p); });
  int moved = 0;
  for (size_t i = 0; i < belief.geometry.size(); ++i) moved += box_moved(belief.geometry.CellCenter(i));
  const MapErrorReport r = EvaluateMapError(plan, floor, belief);
  EXPECT_GT(r.found_share, 0.75);
  EXPECT_LT(r.found_share, 0.9);
  EXPECT_NEAR(r.far_share, double(moved) / r.belief_occupied_cells, 1e-9);
}

TEST(MapError, NoMapFindsNothing) {
  const world::FloorPlan plan = Room();
  const CleanableFloor floor = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
  const MapErrorReport r = EvaluateMapError(plan, floor, Belief([](const Eigen::Vector2d&) { return false; }));
  EXPECT_EQ(r.found_share, 0.0);
  EXPECT_EQ(r.belief_occupied_cells, 0);
  EXPECT_EQ(r.far_share, 0.0);
}

}  // namespace
}  // namespace meander::eval
