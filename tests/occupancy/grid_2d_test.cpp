#include "meander/occupancy/grid_2d.hpp"

#include <gtest/gtest.h>

namespace meander::occupancy {
namespace {

TEST(FillUnknownPinholes, ClosesHolesInFreeSpaceButNotTheUnknownOutside) {
  OccupancyGrid2D g;
  g.geometry.width = 10;
  g.geometry.height = 10;
  g.geometry.resolution = 0.05;
  g.cells.assign(g.geometry.size(), CellState::kUnknown);
  for (int r = 2; r < 8; ++r)
    for (int c = 2; c < 8; ++c) g.cells[g.geometry.Index(c, r)] = CellState::kFree;
  g.cells[g.geometry.Index(4, 4)] = CellState::kUnknown;   // a pinhole
  g.cells[g.geometry.Index(5, 5)] = CellState::kOccupied;  // an obstacle stays
  const OccupancyGrid2D f = FillUnknownPinholes(g);
  EXPECT_EQ(f.At(4, 4), CellState::kFree);
  EXPECT_EQ(f.At(5, 5), CellState::kOccupied);
  EXPECT_EQ(f.At(1, 5), CellState::kUnknown);  // outside the seen area: 3 free neighbours only
  EXPECT_EQ(f.At(0, 0), CellState::kUnknown);
}

}  // namespace
}  // namespace meander::occupancy
