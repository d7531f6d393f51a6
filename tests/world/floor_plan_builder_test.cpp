#include "meander/world/floor_plan_builder.hpp"

#include <gtest/gtest.h>

namespace meander::world {
namespace {

TEST(FloorPlanBuilder, RectangleRoomHasFreeInteriorAndWallsAround) {
  const FloorPlan plan = MakeRectangleRoom(2.0, 1.0, 2.5, 0.05, 0.1);
  EXPECT_EQ(plan.grid.width, 40 + 4);
  EXPECT_EQ(plan.grid.height, 20 + 4);
  EXPECT_DOUBLE_EQ(plan.grid.origin_x, -0.1);
  EXPECT_EQ(CountFreeCells(plan), 40u * 20u);
  int col = 0, row = 0;
  ASSERT_TRUE(plan.grid.CellOf(0.025, 0.025, &col, &row));
  EXPECT_EQ(plan.cells[plan.grid.Index(col, row)], CellClass::kFree);
  EXPECT_TRUE(plan.Spans(plan.grid.Index(col, row)).empty());
  ASSERT_TRUE(plan.grid.CellOf(-0.025, 0.5, &col, &row));
  const size_t wall = plan.grid.Index(col, row);
  EXPECT_EQ(plan.cells[wall], CellClass::kOccupied);
  ASSERT_EQ(plan.Spans(wall).size(), 1u);
  EXPECT_FLOAT_EQ(plan.Spans(wall)[0].z_max, 2.5f);
  ASSERT_TRUE(plan.grid.CellOf(2.025, 0.5, &col, &row));
  EXPECT_EQ(plan.cells[plan.grid.Index(col, row)], CellClass::kOccupied);
}

TEST(FloorPlanBuilder, TableLegsBlockTheRobotButTheTopDoesNot) {
  FloorPlan plan = MakeRectangleRoom(3.0, 3.0, 2.5, 0.02);
  AddTable(plan, "table", {1.0, 1.0}, {2.0, 1.8}, 0.72, 0.03, 0.06);
  int col = 0, row = 0;
  ASSERT_TRUE(plan.grid.CellOf(1.03, 1.03, &col, &row));  // a leg
  EXPECT_TRUE(plan.BlocksBelow(plan.grid.Index(col, row), 0.1));
  ASSERT_TRUE(plan.grid.CellOf(1.5, 1.4, &col, &row));  // under the top
  const size_t under = plan.grid.Index(col, row);
  EXPECT_FALSE(plan.BlocksBelow(under, 0.1));
  EXPECT_FALSE(plan.BlocksAtHeight(under, 0.1));
  EXPECT_TRUE(plan.BlocksAtHeight(under, 0.71));
  EXPECT_EQ(plan.furniture.size(), 5u);
}

TEST(FloorPlanBuilder, OverlappingSpansMergeAndThinPiecesSurvive) {
  FloorPlan plan = MakeRectangleRoom(2.0, 2.0, 2.5, 0.1);
  AddBox(plan, "a", {0.5, 0.5}, {1.0, 1.0}, 0.4);
  AddFurniturePiece(plan, {"b", RectanglePolygon({0.5, 0.5}, {1.0, 1.0}), 0.3, 0.9});
  AddFurniturePiece(plan, {"thin", RectanglePolygon({1.51, 1.51}, {1.53, 1.53}), 0.0, 0.5});
  int col = 0, row = 0;
  ASSERT_TRUE(plan.grid.CellOf(0.75, 0.75, &col, &row));
  auto s = plan.Spans(plan.grid.Index(col, row));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FLOAT_EQ(s[0].z_min, 0.0f);
  EXPECT_FLOAT_EQ(s[0].z_max, 0.9f);
  ASSERT_TRUE(plan.grid.CellOf(1.52, 1.52, &col, &row));
  EXPECT_TRUE(plan.BlocksBelow(plan.grid.Index(col, row), 0.1));
}

TEST(FloorPlanBuilder, PolygonFillUsesCellCentres) {
  FloorPlan plan = MakeEmptyPlan({10, 10, 1.0, 0.0, 0.0}, CellClass::kFree);
  // Triangle covering centres (0.5,0.5), (1.5,0.5), (0.5,1.5) only.
  SetCellsInPolygon(plan, {{0.0, 0.0}, {2.2, 0.0}, {0.0, 2.2}}, CellClass::kOccupied);
  RebuildSpans(plan);
  EXPECT_EQ(CountFreeCells(plan), 97u);
  EXPECT_EQ(plan.cells[plan.grid.Index(1, 1)], CellClass::kFree);
  EXPECT_TRUE(PointInPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0.5, 0.5}));
  EXPECT_FALSE(PointInPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {1.5, 0.5}));
}

}  // namespace
}  // namespace meander::world
