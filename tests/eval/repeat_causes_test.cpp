#include "meander/eval/repeat_causes.hpp"

#include <gtest/gtest.h>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

PathStretch Line(int owner, double x0, double x1, double y) {
  PathStretch s{owner, {}};
  const double step = x1 > x0 ? 0.01 : -0.01;
  for (double x = x0; step * (x1 - x) >= -1e-9; x += step) s.poses.push_back({x, y, x1 > x0 ? 0.0 : kPi});
  return s;
}

// The run's whole coverage: every stretch in order (they lie apart, so a break between them).
occupancy::PortCoverage SweepAll(const CleanableFloor& floor, const std::vector<PathStretch>& path) {
  occupancy::PortCoverage c(floor.geometry, 0.3);
  for (const PathStretch& s : path) {
    c.Break();
    for (const Pose2& p : s.poses) c.AddPose(p);
  }
  return c;
}

RepeatCause CauseAt(const CleanableFloor& floor, const RepeatBreakdown& b, double x, double y) {
  int c = 0, r = 0;
  floor.geometry.CellOf(x, y, &c, &r);
  return RepeatCause(b.cause[floor.geometry.Index(c, r)]);
}

// Four strips of a 6 m x 3 m room, each swept twice by a different pair of motions, and one
// strip swept once: each repeated strip gets its own cause, the strip swept once none, and the
// areas add up to the repeated coverage of the whole run.
TEST(AttributeRepeats, EachPairOfMotionsGetsItsOwnCause) {
  const world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
  const CleanableFloor floor = ComputeCleanableFloor(plan, Pose2(0.5, 0.5, 0.0), CoverageOptions{});
  const std::vector<PathStretch> path = {
      Line(0, 0.5, 5.5, 0.5),                 // part 0 along y = 0.5 ...
      Line(kTransitStretch, 5.0, 3.5, 0.5),   // ... a transit back over its east end
      Line(1, 0.5, 2.5, 0.5),                 // part 1 over its west end
      Line(0, 0.5, 5.5, 1.5),                 // part 0 again, a lane along y = 1.5 ...
      Line(kEdgeStretch, 0.5, 2.5, 1.5),      // ... the edge pass over its west half
      Line(kSweepStretch, 3.5, 5.0, 1.5),     // ... a sweep over its east end
      Line(2, 0.5, 5.5, 2.5),                 // part 2 along y = 2.5, swept once
  };
  const occupancy::PortCoverage cleaned = SweepAll(floor, path);
  const RepeatBreakdown b = AttributeRepeats(floor, cleaned, path, 0.3);
  EXPECT_EQ(CauseAt(floor, b, 4.2, 0.5), RepeatCause::kTransit);
  EXPECT_EQ(CauseAt(floor, b, 1.5, 0.5), RepeatCause::kParts);
  EXPECT_EQ(CauseAt(floor, b, 1.5, 1.5), RepeatCause::kPartAndEdge);
  EXPECT_EQ(CauseAt(floor, b, 4.2, 1.5), RepeatCause::kSweeps);
  EXPECT_EQ(CauseAt(floor, b, 3.0, 1.5), RepeatCause::kNone);
  EXPECT_EQ(CauseAt(floor, b, 3.0, 2.5), RepeatCause::kNone);
  // Strips 1.5 m (transit, sweep) and 2 m (parts, part and edge) long under the port, 16 cells of
  // 2 cm across.
  EXPECT_NEAR(b.m2[size_t(RepeatCause::kTransit)], 1.5 * 0.32, 0.05);
  EXPECT_NEAR(b.m2[size_t(RepeatCause::kSweeps)], 1.5 * 0.32, 0.05);
  EXPECT_NEAR(b.m2[size_t(RepeatCause::kParts)], 2.0 * 0.32, 0.05);
  EXPECT_NEAR(b.m2[size_t(RepeatCause::kPartAndEdge)], 2.0 * 0.32, 0.05);
  EXPECT_EQ(b.m2[size_t(RepeatCause::kWithinPart)], 0.0);
  const CoverageReport rep = EvaluateCoverage(floor, cleaned);
  EXPECT_NEAR(b.repeated_m2, rep.repeated * rep.cleaned_m2, 1e-9);
}

// One part driving a lane out and the same lane back (a retrace) repeats its own floor; the edge
// pass going twice round the same wall repeats only itself.
TEST(AttributeRepeats, APartOrThePassOverItsOwnTrackRepeatsItself) {
  const world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
  const CleanableFloor floor = ComputeCleanableFloor(plan, Pose2(0.5, 0.5, 0.0), CoverageOptions{});
  PathStretch out_and_back = Line(0, 0.5, 3.0, 0.8);
  const PathStretch back = Line(0, 3.0, 0.5, 0.8);
  out_and_back.poses.insert(out_and_back.poses.end(), back.poses.begin(), back.poses.end());
  const std::vector<PathStretch> path = {out_and_back, Line(kEdgeStretch, 0.5, 5.5, 2.2),
                                         Line(kEdgeStretch, 0.5, 5.5, 2.2)};
  const occupancy::PortCoverage cleaned = SweepAll(floor, path);
  const RepeatBreakdown b = AttributeRepeats(floor, cleaned, path, 0.3);
  EXPECT_EQ(CauseAt(floor, b, 1.5, 0.8), RepeatCause::kWithinPart);
  EXPECT_EQ(CauseAt(floor, b, 3.0, 2.2), RepeatCause::kEdgePass);
  EXPECT_NEAR(b.m2[size_t(RepeatCause::kEdgePass)], 5.0 * 0.32, 0.05);  // 16 cells of 2 cm under the port
}

// The picture shows every cause in its own colour, in proportion to its area.
TEST(AttributeRepeats, ThePictureColoursEachCause) {
  const world::FloorPlan plan = world::MakeRectangleRoom(6.0, 3.0, 2.5, 0.02);
  const CleanableFloor floor = ComputeCleanableFloor(plan, Pose2(0.5, 0.5, 0.0), CoverageOptions{});
  const std::vector<PathStretch> path = {Line(0, 0.5, 5.5, 0.5), Line(kTransitStretch, 5.5, 4.5, 0.5),
                                         Line(1, 0.5, 4.5, 0.5)};
  const occupancy::PortCoverage cleaned = SweepAll(floor, path);
  const RepeatBreakdown b = AttributeRepeats(floor, cleaned, path, 0.3);
  const io::Canvas c = DrawRepeatCauses(plan, floor, b, cleaned, EvaluateCoverage(floor, cleaned).cleaned_m2);
  size_t transit = 0, parts = 0;
  for (int r = 0; r < c.height(); ++r)
    for (int col = 0; col < c.width(); ++col) {
      const io::Rgb p = c.GetPixel(col, r);
      transit += p.r == 90 && p.g == 110 && p.b == 230;
      parts += p.r == 225 && p.g == 40 && p.b == 40;
    }
  // Two parts over 4 m, the transit over part 0 alone beyond them 1 m (each colour also in a
  // legend swatch of 12 x 12 px).
  ASSERT_GT(transit, 144u);
  EXPECT_NEAR(double(parts - 144) / double(transit - 144), 4.0, 0.5);
}

}  // namespace
}  // namespace meander::eval
