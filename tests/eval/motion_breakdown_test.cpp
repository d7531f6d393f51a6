#include "meander/eval/motion_breakdown.hpp"

#include <gtest/gtest.h>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

bool Same(io::Rgb a, io::Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

size_t CountColour(const io::Canvas& c, io::Rgb colour) {
  size_t n = 0;
  for (int r = 0; r < c.height(); ++r)
    for (int col = 0; col < c.width(); ++col) n += Same(c.GetPixel(col, r), colour);
  return n;
}

// One straight pass of the port along a room, then the same stretch again as a transit: the
// parts' own floor is swept once, the transit's alone once too, and both add up to the path.
TEST(CoverageByMotion, EachMotionCountsItsOwnPathAndFloor) {
  const world::FloorPlan plan = world::MakeRectangleRoom(4.0, 2.0, 2.5, 0.02);
  CoverageOptions o;
  const CleanableFloor floor = ComputeCleanableFloor(plan, Pose2(0.5, 1.0, 0.0), o);
  PathStretch part{0, {}}, transit{kTransitStretch, {}};
  for (double x = 0.5; x <= 3.5 + 1e-9; x += 0.01) part.poses.push_back({x, 1.0, 0.0});
  for (double x = 3.5; x >= 0.5 - 1e-9; x -= 0.01) transit.poses.push_back({x, 1.0, kPi});
  const auto m = CoverageByMotion(floor, {part, transit}, 0.3);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].motion, "parts");
  EXPECT_NEAR(m[0].length_m, 3.0, 1e-6);
  EXPECT_NEAR(m[1].length_m, 3.0, 1e-6);
  EXPECT_EQ(m[2].length_m, 0.0);
  EXPECT_EQ(m[3].cleaned_m2, 0.0);
  // 3 m x 0.3 m each (16 cells of 2 cm across the port, 151 along); swept once by each motion alone.
  EXPECT_NEAR(m[0].cleaned_m2, 0.966, 0.02);
  EXPECT_NEAR(m[1].cleaned_m2, 0.966, 0.02);
  EXPECT_LT(m[0].repeated, 0.05);
  EXPECT_LT(m[1].repeated, 0.05);
}

// The same part and transit back, then a second part over the first one's floor: with the port
// off on the transit, the floor is swept twice (the two parts), not three times, and the transit
// adds nothing, so a transit over a part's floor is what makes it repeated in the full count.
TEST(CoverageWithoutTransit, TheTransitsCleanNothingAndRepeatNothing) {
  const world::FloorPlan plan = world::MakeRectangleRoom(4.0, 2.0, 2.5, 0.02);
  CoverageOptions o;
  const CleanableFloor floor = ComputeCleanableFloor(plan, Pose2(0.5, 1.0, 0.0), o);
  PathStretch part{0, {}}, transit{kTransitStretch, {}}, other_side{1, {}};
  for (double x = 0.5; x <= 3.5 + 1e-9; x += 0.01) part.poses.push_back({x, 1.0, 0.0});
  for (double x = 3.5; x >= 0.5 - 1e-9; x -= 0.01) transit.poses.push_back({x, 1.15, kPi});
  for (double x = 0.5; x <= 3.5 + 1e-9; x += 0.01) other_side.poses.push_back({x, 0.7, 0.0});
  const CoverageReport all = EvaluateCoverage(floor, [&] {
    occupancy::PortCoverage c(floor.geometry, 0.3);
    for (const PathStretch* s : {&part, &transit, &other_side}) {
      c.Break();
      for (const Pose2& p : s->poses) c.AddPose(p);
    }
    return c;
  }());
  const CoverageReport without = CoverageWithoutTransit(floor, {part, transit, other_side}, 0.3);
  // Two lanes 0.6 m apart with a 0.3 m port: about 2 x 0.93 m^2, nothing repeated.
  EXPECT_NEAR(without.cleaned_m2, 2 * 0.93, 0.08);
  EXPECT_LT(without.repeated, 0.05);
  // The transit 0.15 m beside the first lane cleans a strip of its own and repeats half its width.
  EXPECT_GT(all.cleaned_m2, without.cleaned_m2 + 0.35);
  EXPECT_GT(all.repeated, 0.15);  // 0.45 of 2.3 m^2
}

// The picture's bars are as long as the figures: the parts' colour covers 2.5 times the pixels of
// the edge pass's (path 100 m against 25 m; floor 10 m^2 half repeated against 5 m^2 once), and a
// motion that never ran has no bar.
TEST(CoverageByMotion, ThePictureDrawsBarsInProportion) {
  const std::vector<MotionShare> m = {
      {"parts", 100.0, 10.0, 0.5}, {"transit", 50.0, 4.0, 0.5}, {"sweeps", 0.0, 0.0, 0.0}, {"edge_pass", 25.0, 5.0, 0.0}};
  const io::Canvas c = DrawMotionBreakdown(m, {{"home", 10.0}, {"to_part", 40.0}}, 20.0, "test");
  const size_t parts = CountColour(c, {60, 160, 80}), edge = CountColour(c, {60, 110, 200});
  ASSERT_GT(edge, 0u);
  EXPECT_NEAR(double(parts) / double(edge), 2.5, 0.1);
  EXPECT_EQ(CountColour(c, {230, 150, 40}), 0u);  // sweeps
}

}  // namespace
}  // namespace meander::eval
