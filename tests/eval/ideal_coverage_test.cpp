#include "meander/eval/ideal_coverage.hpp"

#include <gtest/gtest.h>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

TEST(IdealCoverage, AnEmptyRoomIsCleanedAlmostWhollyWithFewRepeatsAndTheRobotComesHome) {
  const world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  const Pose2 dock(0.4, 0.4, 0.0);
  const IdealCoverageRun r = RunIdealCoverage(plan, dock, {}, {});
  EXPECT_GE(r.report.coverage, 0.99);
  // Only lane ends repeat: about 0.05 m^2 per switch, 11 lanes.
  EXPECT_LE(r.report.repeated, 0.12);
  EXPECT_GT(r.report.repeated, 0.0);
  EXPECT_EQ(r.cells, 1);
  EXPECT_EQ(r.cells_unreached, 0);
  // Lanes of 3.67 m (0.165 m off each wall) and the way home.
  EXPECT_LT(r.path_length_m, 1.3 * r.report.cleanable_m2 / 0.3);
  const Pose2& end = r.path.back().poses.back();
  EXPECT_NEAR(end.x, dock.x, 1e-9);
  EXPECT_NEAR(end.y, dock.y, 1e-9);
  EXPECT_LE(r.report.cleaned_m2, r.report.cleanable_m2 + 1e-9);
}

TEST(IdealCoverage, BothRoomsThroughAnEightyCentimetreDoorAreCleaned) {
  world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
  world::SetCellsInRect(plan, {2.96, 0.0}, {3.04, 3.0}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {2.96, 1.1}, {3.04, 1.9}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  const IdealCoverageRun r = RunIdealCoverage(plan, {1.0, 1.5, 0.0}, {}, {});
  EXPECT_GE(r.report.coverage, 0.97);
  EXPECT_GE(r.cells, 2);
  EXPECT_EQ(r.cells_unreached, 0);
  // Every pose of the path is a collision-free centre.
  for (const PathStretch& s : r.path) {
    for (const Pose2& p : s.poses) {
      int c = 0, row = 0;
      r.floor.geometry.CellOf(p.x, p.y, &c, &row);
      ASSERT_TRUE(r.floor.geometry.Contains(c, row));
      ASSERT_EQ(r.floor.centre_reachable[r.floor.geometry.Index(c, row)], 1) << p.x << " " << p.y;
    }
  }
}

TEST(IdealCoverage, ARoomWithACupboardInTheMiddleIsCleanedRoundItWithinTheRepeatTarget) {
  // The cupboard splits the sweep into four cells; the ways between them run over floor cleaned
  // already, and the lane ends repeat as in the empty room: still under the 25 % of issue 5.
  world::FloorPlan plan = world::MakeRectangleRoom(5.0, 4.0, 2.5, 0.02);
  world::SetCellsInRect(plan, {1.8, 1.4}, {3.2, 2.6}, world::CellClass::kOccupied);
  world::RebuildSpans(plan);
  const IdealCoverageRun r = RunIdealCoverage(plan, {0.4, 0.4, 0.0}, {}, {});
  EXPECT_GE(r.cells, 4);
  // Strips under 0.1 m beside the lanes are left by design (BoustrophedonOptions::edge_strip).
  EXPECT_GE(r.report.coverage, 0.97);
  EXPECT_LE(r.report.repeated, 0.25);
  EXPECT_GT(r.repeat_causes.m2[size_t(RepeatCause::kWithinPart)], 0.0);
}

TEST(IdealCoverage, HalfCircleSwitchesSweepNothingOfTheLanesAgainButLeaveTheCornersBeyond) {
  // The paper's switch (turn, a lane distance across, turn) sweeps the two lanes' ends again; a
  // half circle round a point between them keeps the port's inner end there, so it sweeps only
  // floor beyond them, and leaves the corners outside the circle.
  const world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  IdealCoverageOptions turns, half;
  half.lane_switch = "half_circle";
  const IdealCoverageRun a = RunIdealCoverage(plan, {0.4, 0.4, 0.0}, {}, turns);
  const IdealCoverageRun b = RunIdealCoverage(plan, {0.4, 0.4, 0.0}, {}, half);
  const double within_a = a.repeat_causes.m2[size_t(RepeatCause::kWithinPart)];
  const double within_b = b.repeat_causes.m2[size_t(RepeatCause::kWithinPart)];
  EXPECT_GT(within_a, 0.5);
  EXPECT_LT(within_b, 0.5 * within_a);
  EXPECT_LT(b.report.coverage, a.report.coverage);
  EXPECT_GE(b.report.coverage, 0.97);
}

}  // namespace
}  // namespace meander::eval
