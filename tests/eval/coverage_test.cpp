#include "meander/eval/coverage.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "meander/core/angles.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::eval {
namespace {

// Meander lanes at y = y0, y0 + 0.3, ... from x0 to x1 with turns and 0.3 m switches,
// 0.01 m per cycle, all collision-free in a room whose walls are >= 0.165 m away.
std::vector<Pose2> Meander(double x0, double x1, double y0, int lanes) {
  std::vector<Pose2> path;
  for (int k = 0; k < lanes; ++k) {
    const double y = y0 + 0.3 * k;
    const bool fwd = k % 2 == 0;
    const int n = int(std::round((x1 - x0) / 0.01));
    for (int i = 0; i <= n; ++i) path.push_back({fwd ? x0 + 0.01 * i : x1 - 0.01 * i, y, fwd ? 0.0 : kPi});
    if (k + 1 == lanes) break;
    const double xe = fwd ? x1 : x0, th0 = fwd ? 0.0 : kPi, turn = fwd ? kPi / 2 : -kPi / 2;
    for (int i = 1; i <= 20; ++i) path.push_back({xe, y, WrapAngle(th0 + turn * i / 20)});
    for (int i = 1; i <= 30; ++i) path.push_back({xe, y + 0.01 * i, kPi / 2});
    for (int i = 1; i <= 20; ++i) path.push_back({xe, y + 0.3, WrapAngle(kPi / 2 + turn * i / 20)});
  }
  return path;
}

TEST(Coverage, CleanableFloorOfARectangularRoomIsTheRoomLessAThinRim) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 2.0, 2.5, 0.02);
  const CleanableFloor f = ComputeCleanableFloor(plan, {1.5, 1.0, 0.0}, {});
  EXPECT_TRUE(f.dock_reachable);
  // Centres at >= 0.165 m from the walls, port 0.15 m to each side: a 0.015 m rim stays dirty,
  // which on a 0.02 m grid is one row of cells along every wall.
  const double expected = (3.0 - 2 * 0.02) * (2.0 - 2 * 0.02);
  EXPECT_NEAR(f.cleanable_m2, expected, 0.03);
  EXPECT_LT(f.cleanable_m2, 6.0);
}

TEST(Coverage, ARoomBehindAClosedWallIsNotCleanableButThroughAnEightyCentimetreDoorItIs) {
  for (bool door : {false, true}) {
    world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
    world::SetCellsInRect(plan, {2.96, 0.0}, {3.04, 3.0}, world::CellClass::kOccupied);
    if (door) world::SetCellsInRect(plan, {2.96, 1.1}, {3.04, 1.9}, world::CellClass::kFree);
    world::RebuildSpans(plan);
    const CleanableFloor f = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
    int c = 0, r = 0;
    f.geometry.CellOf(4.5, 1.5, &c, &r);
    EXPECT_EQ(f.cleanable[f.geometry.Index(c, r)], door ? 1 : 0) << "door " << door;
    EXPECT_NEAR(f.cleanable_m2, door ? 17.6 : 8.7, 0.3) << "door " << door;
  }
}

TEST(Coverage, TheRoomBehindADoorAHairWiderThanTheBodyIsCleanableButCountedAsBehindATightGap) {
  // Two 3 m x 3 m rooms; the door is 0.8 m, or 0.36 m (0.015 m to spare each side of the 0.33 m
  // body, less than the 0.02 m tight margin).
  for (double door : {0.8, 0.36}) {
    world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
    world::SetCellsInRect(plan, {2.96, 0.0}, {3.04, 3.0}, world::CellClass::kOccupied);
    world::SetCellsInRect(plan, {2.96, 1.5 - 0.5 * door}, {3.04, 1.5 + 0.5 * door}, world::CellClass::kFree);
    world::RebuildSpans(plan);
    const CleanableFloor f = ComputeCleanableFloor(plan, {1.0, 1.5, 0.0}, {});
    int c = 0, r = 0;
    f.geometry.CellOf(4.5, 1.5, &c, &r);
    const size_t beyond = f.geometry.Index(c, r);
    f.geometry.CellOf(1.5, 1.5, &c, &r);
    const size_t here = f.geometry.Index(c, r);
    EXPECT_EQ(f.cleanable[beyond], 1) << "door " << door;
    EXPECT_EQ(f.behind_tight_gap[here], 0) << "door " << door;
    EXPECT_EQ(f.behind_tight_gap[beyond], door < 0.5 ? 1 : 0) << "door " << door;
    if (door < 0.5) {
      EXPECT_NEAR(f.behind_tight_gap_m2, 8.7, 0.4);  // the room beyond, about
    } else {
      EXPECT_EQ(f.behind_tight_gap_m2, 0.0);
    }
    // Nothing cleaned: all of it missed.
    const CoverageReport rep = EvaluateCoverage(f, occupancy::PortCoverage(f.geometry, 0.3));
    EXPECT_DOUBLE_EQ(rep.missed_tight_m2, f.behind_tight_gap_m2);
  }
}

TEST(Coverage, CoverageNeverAboveTheCleanableFloorAndCollisionFreePathsCleanOnlyCleanableCells) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 2.14, 2.5, 0.02);
  const CleanableFloor f = ComputeCleanableFloor(plan, {0.2, 0.2, 0.0}, {});
  occupancy::PortCoverage cov(f.geometry, 0.3);
  // Lanes from y = 0.17 to 1.97 (7 lanes), x from 0.17 to 2.83: the body never touches a wall.
  for (const Pose2& p : Meander(0.17, 2.83, 0.17, 7)) cov.AddPose(p);
  const CoverageReport rep = EvaluateCoverage(f, cov);
  EXPECT_LE(rep.coverage, 1.0);
  EXPECT_LE(rep.cleaned_m2, rep.cleanable_m2 + 1e-12);
  EXPECT_DOUBLE_EQ(rep.cleaned_outside_m2, 0.0);
  // The lanes leave only the strips by the two end walls and the corners of the turns.
  EXPECT_GT(rep.coverage, 0.97);
  // Turns and switches re-cover the lane ends: a little repeated coverage, not much.
  EXPECT_GT(rep.repeated, 0.0);
  EXPECT_LT(rep.repeated, 0.15);
  EXPECT_NEAR(rep.cleaned_m2 + rep.missed_m2, rep.cleanable_m2, 1e-9);
}

TEST(Coverage, PictureAndCountMapAreWritten) {
  const world::FloorPlan plan = world::MakeRectangleRoom(2.0, 1.5, 2.5, 0.02);
  const CleanableFloor f = ComputeCleanableFloor(plan, {0.3, 0.3, 0.0}, {});
  occupancy::PortCoverage cov(f.geometry, 0.3);
  const auto path = Meander(0.2, 1.8, 0.2, 3);
  for (const Pose2& p : path) cov.AddPose(p);
  const io::Canvas canvas = DrawCoverage(plan, f, cov, {{0, path}}, {});
  EXPECT_GT(canvas.width(), 100);
  // A cleaned cell is green, a missed cleanable one orange.
  const Eigen::Vector2d cleaned_px = canvas.ToPixel({1.0, 0.2});
  const io::Rgb c = canvas.GetPixel(int(cleaned_px.x()), int(cleaned_px.y()));
  EXPECT_GT(c.g, c.r);
  const Eigen::Vector2d missed_px = canvas.ToPixel({1.0, 1.33});
  const io::Rgb m = canvas.GetPixel(int(missed_px.x()), int(missed_px.y()));
  EXPECT_EQ(m.r, 255);
  EXPECT_EQ(m.g, 120);
  // The body at the path's end is drawn as a dark circle of its radius; its centre is left as it was.
  const Pose2 end = path.back();
  const Eigen::Vector2d rim_px = canvas.ToPixel(end.position() + Eigen::Vector2d(0.0, 0.165));
  const io::Rgb rim = canvas.GetPixel(int(std::lround(rim_px.x())), int(std::lround(rim_px.y())));
  EXPECT_LT(int(rim.r) + rim.g + rim.b, 150) << int(rim.r) << " " << int(rim.g) << " " << int(rim.b);
  const auto dir = std::filesystem::path(MEANDER_BINARY_DIR) / "test_out" / "coverage";
  std::filesystem::remove_all(dir);
  WriteCoverageCountMap(cov, (dir / "coverage.yaml").string());
  const std::string pgm = io::ReadFile((dir / "coverage.pgm").string());
  EXPECT_EQ(pgm.substr(0, 2), "P5");
  EXPECT_NE(io::ReadFile((dir / "coverage.yaml").string()).find("mode: raw"), std::string::npos);
}

// A plan without a dock: two 3 m x 2.5 m rooms joined by a 0.8 m door in the middle, so that the
// free region's centroid lies in the door. The dock is chosen beside a straight wall: the side
// beams at 90 and 60 degrees (the wall on the left) both see one wall at the body's radius plus
// the gap, as the edge pass needs to start. The cell nearest the centroid at that clearance lies
// by the door jamb's end, whose 60 degree beam looks past the jamb.
TEST(Coverage, AChosenDockStandsBesideAStraightWallNotByADoorJambsEnd) {
  world::FloorPlan plan = world::MakeRectangleRoom(6.1, 2.5, 2.5, 0.02);
  world::SetCellsInRect(plan, {3.0, 0.0}, {3.1, 2.5}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {3.0, 0.85}, {3.1, 1.65}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  const CoverageOptions o;
  const std::optional<Pose2> dock = ChooseDock(plan, o);
  ASSERT_TRUE(dock.has_value());
  EXPECT_EQ(ChooseDock(plan, o)->x, dock->x);  // deterministic
  const RangeScan scan = world::ExpectedRanges(plan, *dock, world::RangeSensorOptions{});
  double r90 = -1.0, r60 = -1.0;
  for (const RangeReading& r : scan.readings) {
    if (!r.hit) continue;
    if (std::abs(AngleDiff(r.bearing, kPi / 2)) < 0.01) r90 = r.range;
    if (std::abs(AngleDiff(r.bearing, kPi / 3)) < 0.01) r60 = r.range;
  }
  const double beside = o.robot_radius + 0.05;  // ChooseDock's default wall_gap
  EXPECT_NEAR(r90, beside, 0.03) << "dock " << dock->x << ", " << dock->y << ", " << dock->theta;
  EXPECT_NEAR(r60, r90 / std::sin(kPi / 3), 0.03) << "dock " << dock->x << ", " << dock->y << ", " << dock->theta;
}

// The dock faces along the wall beside it, in a room drawn at 20 degrees on the grid (a scanned
// map is rarely in the grid's axes): the clearance gradient alone pointed up to 20 degrees off
// such walls, and the first lane, along the dock's heading, ran into the wall or away from it.
TEST(Coverage, AChosenDockFacesAlongItsWallInARotatedRoom) {
  world::FloorPlan plan = world::MakeEmptyPlan(world::GridGeometry{180, 180, 0.05, -1.0, -1.0},
                                               world::CellClass::kOccupied);
  const double a = DegToRad(20.0);
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a)), o(2.5, 0.2);
  world::SetCellsInPolygon(plan, {o, o + 5.0 * u, o + 5.0 * u + 3.5 * v, o + 3.5 * v}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  const std::optional<Pose2> dock = ChooseDock(plan, CoverageOptions{});
  ASSERT_TRUE(dock.has_value());
  const double along = std::fmod(std::abs(AngleDiff(dock->theta, a)), 0.5 * kPi);
  EXPECT_LT(std::min(along, 0.5 * kPi - along), DegToRad(1.0)) << "heading " << RadToDeg(dock->theta) << " deg";
  // The wall is on the left: the 90 degree beam sees it at the body's radius plus the gap.
  const RangeScan scan = world::ExpectedRanges(plan, *dock, world::RangeSensorOptions{});
  for (const RangeReading& r : scan.readings)
    if (std::abs(AngleDiff(r.bearing, kPi / 2)) < 0.01) {
      EXPECT_TRUE(r.hit);
      EXPECT_NEAR(r.range, CoverageOptions{}.robot_radius + 0.05, 0.05);
    }
}

// Beside a ragged wall in the grid's axes (a scan: its face one cell in and out), the dock faces
// exactly along the axis: the plan's walls mostly run that way, and a local fit alone leaned 6
// degrees toward the cells that stick out (tidybot_home).
TEST(Coverage, AChosenDockBesideARaggedWallFollowsThePlansAxes) {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.05);
  // The south wall, nearest the room's centre with the north one, sticks out a cell at most
  // places east of x = 2 and at few west of it, as tidybot_home's wall beside its dock does.
  for (int k = 0; k < 40; ++k)
    if (k < 20 ? k % 5 == 0 : k % 3 != 0)
      world::SetCellsInRect(plan, {1.0 + 0.05 * k, 0.0}, {1.05 + 0.05 * k, 0.05}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {0.0, 2.95}, {4.0, 3.0}, world::CellClass::kOccupied);  // the north one farther
  world::RebuildSpans(plan);
  const std::optional<Pose2> dock = ChooseDock(plan, CoverageOptions{});
  ASSERT_TRUE(dock.has_value());
  EXPECT_LT(dock->y, 0.5) << "dock " << dock->x << ", " << dock->y;
  const double along = std::fmod(std::abs(dock->theta), 0.5 * kPi);
  EXPECT_LT(std::min(along, 0.5 * kPi - along), DegToRad(0.2)) << "heading " << RadToDeg(dock->theta) << " deg";
}

}  // namespace
}  // namespace meander::eval
