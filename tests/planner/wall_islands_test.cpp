#include "meander/planner/wall_islands.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;
using testing::SetRect;

// A 5 m x 4 m room with a 1.0 m x 0.6 m block in the middle (a sofa, say) and a chair leg; the
// edge pass's trail round the room's walls, 0.18 m off them.
struct RoomWithBlock {
  occupancy::OccupancyGrid2D grid = MakeBelief(-0.5, -0.5, 5.5, 4.5, 0.05, CellState::kUnknown);
  std::vector<Eigen::Vector2d> trail;
  RoomWithBlock() {
    AddRoom(grid, {0.0, 0.0}, {5.0, 4.0});
    SetRect(grid, {2.0, 1.7}, {3.0, 2.3}, CellState::kOccupied);
    SetRect(grid, {1.0, 3.0}, {1.04, 3.04}, CellState::kOccupied);  // a leg: no island
    for (double x = 0.18; x <= 4.82; x += 0.1) trail.push_back({x, 0.18});
    for (double y = 0.18; y <= 3.82; y += 0.1) trail.push_back({4.82, y});
    for (double x = 4.82; x >= 0.18; x -= 0.1) trail.push_back({x, 3.82});
    for (double y = 3.82; y >= 0.18; y -= 0.1) trail.push_back({0.18, y});
  }
};

TEST(UnfollowedWallIslands, FindsTheBlockTheTrailNeverWentRoundAndNotTheWalls) {
  const RoomWithBlock room;
  const std::vector<WallIsland> islands = UnfollowedWallIslands(room.grid, room.trail);
  ASSERT_EQ(islands.size(), 1u);  // not the walls (followed), not the leg (too short a rim)
  const WallIsland& block = islands[0];
  EXPECT_NEAR(block.centroid.x(), 2.5, 0.05);
  EXPECT_NEAR(block.centroid.y(), 2.0, 0.05);
  EXPECT_NEAR(block.rim_m, 2 * (1.0 + 0.6), 0.3);
  EXPECT_EQ(block.followed_share, 0.0);
  ASSERT_GE(block.approaches.size(), 6u);  // every 0.3 m of a 3.2 m rim, corners aside
  for (const Pose2& a : block.approaches) {
    // Beside the block, on free floor, the block on the left of the heading.
    EXPECT_EQ(room.grid.AtPoint(a.position()), CellState::kFree);
    const double dx = std::max({2.0 - a.x, 0.0, a.x - 3.0}), dy = std::max({1.7 - a.y, 0.0, a.y - 2.3});
    EXPECT_NEAR(std::hypot(dx, dy), 0.21, 0.05) << a.x << " " << a.y;
    const Eigen::Vector2d left(std::cos(a.theta + kPi / 2), std::sin(a.theta + kPi / 2));
    EXPECT_GT(left.dot(Eigen::Vector2d(2.5, 2.0) - a.position()), 0.0) << a.x << " " << a.y << " " << a.theta;
  }
}

TEST(UnfollowedWallIslands, ABlockTheTrailWentRoundIsDone) {
  RoomWithBlock room;
  for (double x = 1.8; x <= 3.2; x += 0.1) room.trail.push_back({x, 1.52});
  for (double y = 1.52; y <= 2.48; y += 0.1) room.trail.push_back({3.18, y});
  for (double x = 3.2; x >= 1.8; x -= 0.1) room.trail.push_back({x, 2.48});
  for (double y = 2.48; y >= 1.52; y -= 0.1) room.trail.push_back({1.82, y});
  EXPECT_TRUE(UnfollowedWallIslands(room.grid, room.trail).empty());
}

TEST(UnfollowedWallIslands, WithoutATrailTheWallsAreAnIslandToo) {
  const RoomWithBlock room;
  const std::vector<WallIsland> islands = UnfollowedWallIslands(room.grid, {});
  ASSERT_EQ(islands.size(), 2u);
  EXPECT_GT(islands[0].rim_m, islands[1].rim_m);  // the walls' rim (18 m) first
  EXPECT_NEAR(islands[0].rim_m, 2 * (5.0 + 4.0), 0.5);
}

}  // namespace
}  // namespace meander::planner
