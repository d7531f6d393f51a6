// Recognising the start stretch of a loop by its views (planner/start_stretch_matcher.hpp), in a
// rendered room: driving the same line along the wall again, with an estimate that has drifted
// 1.4 m and 0.3 rad, the match puts the body back where the start's estimates say it is; a line
// 0.3 m further from the wall is not taken for it.

#include "meander/planner/start_stretch_matcher.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "meander/core/angles.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/panoramic_renderer.hpp"

namespace meander::planner {
namespace {

struct Outcome {
  std::optional<StretchMatch> match;
  Pose2 truth_at_match;
  double best_share = -1.0;
};

// Out along the wall y = 0 at `wall_gap` from it (heading +x, the wall on the right), then 20 m
// later back on the line `back_gap` from the wall with heading off by `back_turn`, the estimate
// off by `drift`. The start's estimates are exact.
Outcome DriveOutAndBack(double wall_gap, double back_gap, double back_turn, const Pose2& drift) {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  world::AddBox(plan, "cupboard", {2.6, 2.4}, {3.4, 3.0}, 1.2);
  world::AddBox(plan, "bed", {0.0, 1.6}, {1.2, 3.0}, 0.5);
  const world::PanoramicRenderer camera(plan, world::RendererOptions{});
  StartStretchMatcher matcher(StartStretchOptions{});
  for (int i = 0; i <= 200; ++i) {  // 2 m out, a cycle a centimetre
    const double t = 0.01 * i;
    const Pose2 pose(0.5 + t, wall_gap, 0.0);
    if (matcher.WantsView(t, pose)) matcher.Add(camera.Render(pose), pose, t, size_t(i));
  }
  EXPECT_EQ(matcher.references(), 20);
  Outcome out;
  for (int i = 0; i <= 200 && !out.match; ++i) {
    const double t = 20.0 + 0.01 * i;
    const Pose2 truth(0.3 + 0.01 * i, back_gap, back_turn);
    const Pose2 estimate = drift * truth;
    if (!matcher.WantsView(t, estimate)) continue;
    out.match = matcher.Add(camera.Render(truth), estimate, t, size_t(1000 + i));
    if (out.match) out.truth_at_match = Pose2(0.3 + 0.01 * double(out.match->record - 1000), back_gap, back_turn);
  }
  out.best_share = matcher.best_share();
  return out;
}

TEST(StartStretchMatcher, TheSameLineAgainIsFoundWhereItIs) {
  const double gap = 0.17;  // body centre to the wall: radius 0.165 + 5 mm
  const Outcome o = DriveOutAndBack(gap, gap + 0.005, 0.03, Pose2(1.2, -0.7, 0.3));
  ASSERT_TRUE(o.match.has_value()) << "nearest " << o.best_share;
  EXPECT_LT(o.match->distance, 0.5 * o.match->scale);
  EXPECT_LT(o.match->pose.DistanceTo(o.truth_at_match), 0.03);
  EXPECT_NEAR(AngleDiff(o.match->pose.theta, o.truth_at_match.theta), 0.0, 0.02);
}

TEST(StartStretchMatcher, ALineFurtherFromTheWallIsNotTakenForIt) {
  const double gap = 0.17;
  const Outcome o = DriveOutAndBack(gap, gap + 0.3, 0.0, Pose2(0.3, 0.2, 0.1));
  EXPECT_FALSE(o.match.has_value());
  EXPECT_GT(o.best_share, 0.5);
}

}  // namespace
}  // namespace meander::planner
