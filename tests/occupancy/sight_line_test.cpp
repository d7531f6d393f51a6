#include "meander/occupancy/sight_line.hpp"

#include <gtest/gtest.h>

namespace meander::occupancy {
namespace {

// A 4 m x 3 m grid at 0.05 m, free, with a wall one cell thick along x = 2.0 .. 2.05 from y = 0
// to y = 2.0 (a door above it, from y = 2.0 to 3.0).
OccupancyGrid2D RoomsWithWall() {
  OccupancyGrid2D g;
  g.geometry.resolution = 0.05;
  g.geometry.width = 80;
  g.geometry.height = 60;
  g.cells.assign(g.geometry.size(), CellState::kFree);
  for (int r = 0; r < 40; ++r) g.cells[g.geometry.Index(40, r)] = CellState::kOccupied;
  return g;
}

TEST(SightLineClear, AWallBetweenTheEndsBlocksAndTheDoorDoesNot) {
  const OccupancyGrid2D g = RoomsWithWall();
  EXPECT_FALSE(SightLineClear(g, {1.5, 1.0}, {2.5, 1.0}));   // straight through the wall
  EXPECT_FALSE(SightLineClear(g, {1.5, 0.2}, {2.6, 1.9}));   // slanted through it
  EXPECT_TRUE(SightLineClear(g, {1.5, 2.5}, {2.5, 2.5}));    // through the door
  EXPECT_TRUE(SightLineClear(g, {0.5, 0.5}, {1.8, 1.7}));    // both on one side
  EXPECT_TRUE(SightLineClear(g, {2.5, 1.0}, {2.5, 1.0}));    // a point sees itself
}

TEST(SightLineClear, ADiagonalThroughTheWallsLastCellIsNotSteppedOver) {
  // The segment crosses the wall's top cell (col 40, row 39: x 2.0-2.05, y 1.95-2.0) only near
  // its corner; a traversal that sampled points instead of visiting cells could miss it.
  const OccupancyGrid2D g = RoomsWithWall();
  EXPECT_FALSE(SightLineClear(g, {1.9, 1.9}, {2.15, 2.1}, 0.0));
  EXPECT_TRUE(SightLineClear(g, {1.9, 2.05}, {2.15, 2.3}, 0.0));
}

TEST(SightLineClear, OccupiedCellsNearTheEndsDoNotBlockUnknownNeverDoes) {
  OccupancyGrid2D g = RoomsWithWall();
  // The end stands 0.06 m from the wall's cells (a body's estimate beside it, with some error):
  // they are within the margin and do not block, whichever way the robot looks ...
  EXPECT_TRUE(SightLineClear(g, {1.96, 1.0}, {1.0, 1.0}, 0.1));
  EXPECT_TRUE(SightLineClear(g, {1.96, 1.0}, {2.5, 1.0}, 0.1));
  // ... but from 0.12 m the wall is beyond the margin and blocks the view through it.
  EXPECT_FALSE(SightLineClear(g, {1.90, 1.0}, {2.5, 1.0}, 0.1));
  EXPECT_TRUE(SightLineClear(g, {1.90, 1.0}, {1.0, 1.0}, 0.1));
  for (CellState& c : g.cells)
    if (c == CellState::kOccupied) c = CellState::kUnknown;
  EXPECT_TRUE(SightLineClear(g, {1.5, 1.0}, {2.5, 1.0}));
  // Ends outside the grid: the part outside is unknown, the wall inside still blocks.
  g = RoomsWithWall();
  EXPECT_FALSE(SightLineClear(g, {-1.0, 1.0}, {2.5, 1.0}));
  EXPECT_TRUE(SightLineClear(g, {-1.0, 2.5}, {5.0, 2.5}));
}

}  // namespace
}  // namespace meander::occupancy
