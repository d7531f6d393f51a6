#include "meander/planner/edge_band.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;

// A 3 m x 2 m room; the edge pass's trail along its south wall, the body's centre 0.18 m off it
// (0.02 m estimate error included), from x = 0.3 to 2.7.
struct Room {
  occupancy::OccupancyGrid2D grid = MakeBelief(-0.5, -0.5, 3.5, 2.5, 0.05, CellState::kUnknown);
  std::vector<Eigen::Vector2d> trail;
  Room() {
    AddRoom(grid, {0.0, 0.0}, {3.0, 2.0});
    for (double x = 0.3; x <= 2.7 + 1e-9; x += 0.1) trail.push_back({x, 0.18});
  }
};

TEST(EdgeBandAlongTrail, TakesTheWallBandBesideTheTrailAndNothingElse) {
  const Room room;
  const occupancy::GridGeometry& g = room.grid.geometry;
  const std::vector<size_t> cells = EdgeBandAlongTrail(room.grid, room.trail, 0.1, 0.35);
  ASSERT_FALSE(cells.empty());
  int along_south = 0;
  for (size_t i : cells) {
    const Eigen::Vector2d p = g.CellCenter(i);
    EXPECT_EQ(room.grid.cells[i], CellState::kFree);
    // In the band: within 0.1 m of the wall ring (the south wall's inner face is at y = 0).
    const double to_wall = std::min({p.y(), 2.0 - p.y(), p.x(), 3.0 - p.x()});
    EXPECT_LE(to_wall, 0.1 + 0.05);
    // Near the trail: never the north wall's band, 1.8 m away.
    EXPECT_LT(p.y(), 0.5);
    along_south += p.y() < 0.05 && p.x() > 0.5 && p.x() < 2.5;
  }
  // The cell row along the south wall, the whole way between the trail's ends, is taken.
  EXPECT_EQ(along_south, 40);
  // Each cell once.
  std::vector<size_t> sorted = cells;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
}

TEST(EdgeBandAlongTrail, ATrailInTheOpenTakesNoFloor) {
  Room room;
  room.trail.clear();
  for (double x = 0.6; x <= 2.4 + 1e-9; x += 0.1) room.trail.push_back({x, 1.0});  // 0.6 m or more from any wall
  EXPECT_TRUE(EdgeBandAlongTrail(room.grid, room.trail, 0.1, 0.35).empty());
}

}  // namespace
}  // namespace meander::planner
