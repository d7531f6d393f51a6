#include "meander/eval/lane_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::eval {
namespace {

// A meander of `lanes` straight lanes of `n` nodes 0.1 m apart, `distance` apart, along angle a.
struct Track {
  std::vector<Eigen::Vector2d> pts;
  std::vector<int> lanes;
};
Track Meander(int lanes, int n, double distance, double a = 0.0) {
  Track t;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), normal(-std::sin(a), std::cos(a));
  for (int k = 0; k < lanes; ++k)
    for (int i = 0; i < n; ++i) {
      const int along = (k % 2 == 0) ? i : n - 1 - i;  // driven back and forth
      t.pts.push_back(0.1 * along * dir + k * distance * normal);
      t.lanes.push_back(k);
    }
  return t;
}

TEST(LaneMeasures, StraightParallelLanesGiveZeroDeviations) {
  const Track t = Meander(5, 20, 0.3, 0.4);
  const LaneMeasures m = ComputeLaneMeasures(t.pts, t.pts, t.lanes, 0.3, 0.4);
  EXPECT_NEAR(m.posdiff, 0.0, 1e-12);
  EXPECT_NEAR(m.lanedev, 0.0, 1e-12);
  EXPECT_NEAR(m.fitdev, 0.0, 1e-7);
  EXPECT_NEAR(m.fitangdev, 0.0, 1e-7);
  EXPECT_NEAR(m.angdiff, 0.0, 1e-7);
  EXPECT_EQ(m.lanes, 5);
  EXPECT_EQ(m.nodes, 100);
}

TEST(LaneMeasures, WrongLaneDistanceShowsInLanedev) {
  const Track t = Meander(4, 20, 0.35);
  EXPECT_NEAR(LaneDev(t.pts, t.lanes, 0.3), 0.05, 1e-12);
}

TEST(LaneMeasures, KnownTiltGivesItsFitangdevAndAngdiff) {
  // Lane 0 along x, lane 1 tilted by +0.05 rad, lane 2 by -0.03 rad.
  Track t;
  const double tilts[] = {0.0, 0.05, -0.03};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 20; ++i) {
      t.pts.push_back(Eigen::Vector2d(0.1 * i * std::cos(tilts[k]), k * 0.3 + 0.1 * i * std::sin(tilts[k])));
      t.lanes.push_back(k);
    }
  EXPECT_NEAR(FitAngDev(t.pts, t.lanes, 0.0), (0.05 + 0.03) / 3, 1e-9);
  // Same answer whichever direction the desired lane is given in.
  EXPECT_NEAR(FitAngDev(t.pts, t.lanes, kPi), (0.05 + 0.03) / 3, 1e-9);
  EXPECT_NEAR(AngDiff(t.pts, t.lanes), (0.05 - 0.03) / 2, 1e-9);
}

TEST(LaneMeasures, FitdevIsTheRmsPerpendicularScatter) {
  // Nodes alternately 1 cm left and right of a straight line: rms perpendicular distance 0.01.
  Track t;
  for (int i = 0; i < 40; ++i) {
    t.pts.push_back({0.1 * i, (i % 2 == 0) ? 0.01 : -0.01});
    t.lanes.push_back(0);
  }
  EXPECT_NEAR(FitDev(t.pts, t.lanes), 0.01, 1e-4);
  const LineFit f = FitLine(t.pts);
  EXPECT_NEAR(f.angle, 0.0, 1e-3);
}

TEST(LaneMeasures, PosdiffIsTheMeanDistance) {
  const Track t = Meander(2, 10, 0.3);
  std::vector<Eigen::Vector2d> est = t.pts;
  for (size_t i = 0; i < est.size(); ++i) est[i] += Eigen::Vector2d(i % 2 == 0 ? 0.03 : 0.0, i % 2 == 0 ? 0.04 : 0.01);
  EXPECT_NEAR(PosDiff(t.pts, est), (0.05 + 0.01) / 2, 1e-12);
}

TEST(LaneMeasures, UndefinedMeasuresAreNaN) {
  const Track t = Meander(1, 10, 0.3);
  EXPECT_TRUE(std::isnan(LaneDev(t.pts, t.lanes, 0.3)));
  EXPECT_TRUE(std::isnan(AngDiff(t.pts, t.lanes)));
  EXPECT_THROW(PosDiff(t.pts, std::span<const Eigen::Vector2d>(t.pts).first(3)), std::invalid_argument);
}

}  // namespace
}  // namespace meander::eval
