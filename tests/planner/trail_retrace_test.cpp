#include "meander/planner/trail_retrace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::planner {
namespace {

// A trail along a wall (x from 0 to 2 at y 0), then into a chair's cage at (2, 0.25) and round
// inside it, on a circle of 0.1 m, `turns` times; a point every centimetre, as the estimated
// path is logged once a cycle at about 0.1 m/s.
std::vector<Eigen::Vector2d> IntoACageAndRound(double turns) {
  std::vector<Eigen::Vector2d> t;
  for (double x = 0.0; x < 2.0; x += 0.01) t.emplace_back(x, 0.0);
  for (double y = 0.0; y < 0.15; y += 0.01) t.emplace_back(2.0, y);  // in between two legs
  const Eigen::Vector2d centre(2.0, 0.25);
  for (double a = 0.0; a < turns * 2 * kPi; a += 0.1) t.push_back(centre + 0.1 * Eigen::Vector2d(std::sin(a), -std::cos(a)));
  return t;
}

double Length(const std::vector<Eigen::Vector2d>& way) {
  double len = 0.0;
  for (size_t i = 1; i < way.size(); ++i) len += (way[i] - way[i - 1]).norm();
  return len;
}

TEST(RetraceTrail, WithoutCutsItIsTheTrailBackwardsForTheLengthAsked) {
  std::vector<Eigen::Vector2d> trail;
  for (double x = 0.0; x <= 3.0; x += 0.01) trail.emplace_back(x, 0.5 * x);
  RetraceOptions o;
  o.length = 1.0;
  const std::vector<Eigen::Vector2d> back = RetraceTrail(trail, o);
  ASSERT_GE(back.size(), 2u);
  EXPECT_EQ(back.front(), trail.back());
  EXPECT_GE(Length(back), 1.0);
  EXPECT_LT(Length(back), 1.0 + o.spacing + 0.02);
  // Every point on the trail, each older than the one before, spaced at least `spacing`.
  for (size_t i = 1; i < back.size(); ++i) {
    EXPECT_NEAR(back[i].y(), 0.5 * back[i].x(), 1e-9);
    EXPECT_LT(back[i].x(), back[i - 1].x());
    EXPECT_GE((back[i] - back[i - 1]).norm(), o.spacing - 1e-9);
  }
  // The back-off stretch (within start_clear of the end) is skipped.
  EXPECT_GE((back[1] - back[0]).norm(), o.start_clear - 1e-9);
}

TEST(RetraceTrail, OutOfAChairsCageAfterCirclingInsideItTheWayItCameIn) {
  const std::vector<Eigen::Vector2d> trail = IntoACageAndRound(5.0);  // 3.1 m round inside
  const Eigen::Vector2d entry(2.0, 0.0);
  // The plain 0.4 m back along the trail stays in the cage.
  RetraceOptions plain;
  plain.length = 0.4;
  const std::vector<Eigen::Vector2d> short_way = RetraceTrail(trail, plain);
  EXPECT_LT((short_way.back() - Eigen::Vector2d(2.0, 0.25)).norm(), 0.12);
  // With loops cut and a reach, out through the way in, and no longer than that way.
  RetraceOptions out = plain;
  out.reach = 0.5;
  out.shortcut = 0.05;
  out.max_length = 10.0;
  const std::vector<Eigen::Vector2d> way = RetraceTrail(trail, out);
  ASSERT_GE(way.size(), 2u);
  EXPECT_GE((way.back() - trail.back()).norm(), 0.5);
  EXPECT_NEAR(way.back().y(), 0.0, 1e-9);  // back on the stretch along the wall
  EXPECT_LT(way.back().x(), entry.x());
  EXPECT_LT(Length(way), 1.2);  // less than one turn in the cage, the way in, 0.5 m on
  // Each cut joins two points of the trail a few centimetres apart (safe between legs).
  for (size_t i = 1; i < way.size(); ++i) EXPECT_LT((way[i] - way[i - 1]).norm(), 0.2);
}

TEST(RetraceTrail, MaxLengthBoundsTheWayAndAShortTrailGivesWhatThereIs) {
  const std::vector<Eigen::Vector2d> trail = IntoACageAndRound(5.0);
  RetraceOptions o;
  o.length = 0.4;
  o.reach = 0.5;  // without cuts the reach is 3 m of circling away
  o.max_length = 1.0;
  EXPECT_LE(Length(RetraceTrail(trail, o)), 1.0 + o.spacing + 0.02);
  const std::vector<Eigen::Vector2d> stub{{0.0, 0.0}, {0.05, 0.0}};
  EXPECT_EQ(RetraceTrail(stub, o).size(), 1u);  // never left start_clear: nothing to retrace
  EXPECT_TRUE(RetraceTrail({}, o).empty());
}

}  // namespace
}  // namespace meander::planner
