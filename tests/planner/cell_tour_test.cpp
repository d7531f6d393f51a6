#include "meander/planner/cell_tour.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meander::planner {
namespace {

// A free w x h cell grid of 0.02 m cells.
struct Corridor {
  occupancy::GridGeometry g;
  std::vector<uint8_t> free;
};
Corridor FreeGrid(int w, int h) {
  Corridor c;
  c.g.resolution = 0.02;
  c.g.width = w;
  c.g.height = h;
  c.free.assign(c.g.size(), 1);
  return c;
}

// A 6 m x 1 m corridor split by three walls with 0.4 m gaps into four rooms in a row: the tour
// from the left end to the left end visits the rooms out and back in order of the way, not of
// their numbering.
TEST(CellTour, RoomsInARowAreVisitedAlongTheWay) {
  Corridor c = FreeGrid(300, 50);
  const occupancy::GridGeometry& g = c.g;
  std::vector<uint8_t>& free = c.free;
  for (int x : {75, 150, 225})
    for (int r = 0; r < g.height; ++r)
      if (r < 15 || r >= 35) free[g.Index(x, r)] = 0;
  GridWays ways(g, free, 0.3, 0.0);
  // One cell of two lanes per room, numbered out of order (3, 0, 2, 1 from the left).
  std::vector<BoustrophedonCell> cells(4);
  const int order[4] = {3, 0, 2, 1};
  for (int room = 0; room < 4; ++room) {
    const double x0 = room * 1.5 + 0.05, x1 = room * 1.5 + 1.4;
    for (double y : {0.3, 0.7}) cells[size_t(order[room])].lanes.push_back({{x0, y}, {x1, y}, y});
  }
  const Eigen::Vector2d home(0.05, 0.5);
  const CellTour tour = PlanCellTour(ways, cells, home, home);
  ASSERT_EQ(tour.steps.size(), 4u);
  // Out along the corridor and back (or the reverse): the rooms in the order of the way.
  std::vector<int> rooms;
  for (const auto& [cell, corner] : tour.steps)
    for (int room = 0; room < 4; ++room)
      if (size_t(order[room]) == cell) rooms.push_back(room);
  const bool out = rooms == std::vector<int>{0, 1, 2, 3}, back = rooms == std::vector<int>{3, 2, 1, 0};
  EXPECT_TRUE(out || back);
  EXPECT_LE(tour.length_m, tour.greedy_length_m + 1e-9);
  // No shorter than out to the far room and back; no longer than that and a few lane switches.
  EXPECT_GE(tour.length_m, 2 * (4.55 - 0.05) - 0.3);
  EXPECT_LE(tour.length_m, 2 * (5.95 - 0.05) + 1.0);
}

TEST(CellTour, ACellNoWayLeadsToIsLeftOut) {
  Corridor c = FreeGrid(200, 50);
  const occupancy::GridGeometry& g = c.g;
  std::vector<uint8_t>& free = c.free;
  for (int r = 0; r < g.height; ++r) free[g.Index(100, r)] = 0;  // a closed wall
  GridWays ways(g, free, 0.3, 0.0);
  std::vector<BoustrophedonCell> cells(2);
  cells[0].lanes.push_back({{0.2, 0.5}, {1.8, 0.5}, 0.5});
  cells[1].lanes.push_back({{2.2, 0.5}, {3.8, 0.5}, 0.5});
  const CellTour tour = PlanCellTour(ways, cells, {0.1, 0.5}, {0.1, 0.5});
  ASSERT_EQ(tour.steps.size(), 1u);
  EXPECT_EQ(tour.steps[0].first, 0u);
}

}  // namespace
}  // namespace meander::planner
