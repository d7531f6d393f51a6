#include "meander/planner/retrace.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace meander::planner {
namespace {

// A straight drive along +x from 0 to `to` in 1 cm steps.
std::vector<Pose2> Drive(double from, double to) {
  std::vector<Pose2> path;
  const double step = from < to ? 0.01 : -0.01;
  for (double x = from; step > 0 ? x <= to + 1e-9 : x >= to - 1e-9; x += step) path.push_back({x, 0.0, 0.0});
  return path;
}

TEST(RetraceTrail, GoesBackTheWayTheBodyCameBeyondTheLastTenCentimetres) {
  const std::vector<Pose2> path = Drive(0.0, 3.0);
  const RetracePath back = RetraceTrail(path, {}, 1.0);
  ASSERT_GE(back.points.size(), 3u);
  EXPECT_NEAR(back.points.front().x(), 3.0, 1e-9);
  // The first point after here lies beyond 0.1 m, the last about 1 m back.
  EXPECT_LE(back.points[1].x(), 2.9 + 1e-9);
  EXPECT_NEAR(back.points.back().x(), 3.0 - 1.0, 0.06);
  EXPECT_NEAR(path[back.to].x, back.points.back().x(), 1e-12);
  for (size_t k = 1; k < back.points.size(); ++k) EXPECT_LT(back.points[k].x(), back.points[k - 1].x());
}

TEST(RetraceTrail, ASecondRetraceGoesOnFromWhereTheFirstEndedNotBackIntoTheCorner) {
  // In to x = 3 (the corner), a first retrace of 0.5 m driven back, then a second of 1 m asked.
  std::vector<Pose2> path = Drive(0.0, 3.0);
  const RetracePath first = RetraceTrail(path, {}, 0.5);
  const double first_end = first.points.back().x();
  ASSERT_NEAR(first_end, 2.5, 0.06);
  const size_t begin = path.size();
  for (const Pose2& p : Drive(3.0, first_end)) path.push_back(p);
  const std::vector<RetraceSpan> spans{{begin, path.size(), first.to}};

  const RetracePath second = RetraceTrail(path, spans, 1.0);
  // Without the span the walk runs back over the retrace into the corner at x = 3, and out again.
  const RetracePath naive = RetraceTrail(path, {}, 1.0);
  double deepest = 0.0;
  for (const Eigen::Vector2d& p : naive.points) deepest = std::max(deepest, p.x());
  EXPECT_GT(deepest, 2.9);
  // With it, every point lies behind the first retrace's end, 1 m further toward the start.
  for (size_t k = 1; k < second.points.size(); ++k) EXPECT_LT(second.points[k].x(), first_end + 1e-9);
  EXPECT_NEAR(second.points.back().x(), first_end - 1.0, 0.06);
  EXPECT_LT(second.to, first.to);
}

TEST(RetraceTrail, StackedRetracesAreAllPassedOver) {
  // Three retraces in a row (0.5, 1, 2 m), each driven: the body ends 3.5 m back along the way in.
  std::vector<Pose2> path = Drive(0.0, 5.0);
  std::vector<RetraceSpan> spans;
  for (double length : {0.5, 1.0, 2.0}) {
    const RetracePath back = RetraceTrail(path, spans, length);
    const size_t begin = path.size();
    for (const Pose2& p : Drive(path.back().x, back.points.back().x())) path.push_back(p);
    spans.push_back({begin, path.size(), back.to});
  }
  EXPECT_NEAR(path.back().x, 5.0 - 3.5, 0.25);
}

TEST(RetraceTrail, AnEmptyPathGivesNoWayBack) {
  EXPECT_TRUE(RetraceTrail({}, {}, 1.0).points.empty());
}

}  // namespace
}  // namespace meander::planner
