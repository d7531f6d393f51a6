// Range-sensor correction against the followed wall (paper §3.4).

#include "meander/localization/range_correction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/localization/resampling.hpp"

namespace meander::localization {
namespace {

const WallLine kWallAtY05{{0.0, 0.5}, {1.0, 0.0}};  // wall y = 0.5, to the robot's left

TEST(ExpectedRange, RayCastAgainstLine) {
  // Straight left: 0.5 m; 45° to the left: 0.5·√2; straight ahead: parallel, a miss.
  EXPECT_NEAR(ExpectedRange({0, 0, 0}, kPi / 2, kWallAtY05, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(ExpectedRange({0, 0, 0}, kPi / 4, kWallAtY05, 1.0), 0.5 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(ExpectedRange({0, 0, 0}, 0.0, kWallAtY05, 1.0), 1.0);
  // Pointing away from the wall: a miss.
  EXPECT_EQ(ExpectedRange({0, 0, 0}, -kPi / 2, kWallAtY05, 1.0), 1.0);
  // Beyond the maximum range: a miss.
  EXPECT_EQ(ExpectedRange({0, -0.7, 0}, kPi / 2, kWallAtY05, 1.0), 1.0);
  // The heading rotates the beam; the line direction's length and sign do not matter.
  const WallLine w2{{3.0, 0.5}, {-2.0, 0.0}};
  EXPECT_NEAR(ExpectedRange({0, 0, 0.3}, kPi / 2 - 0.3, w2, 1.0), 0.5, 1e-12);
}

TEST(RangeCorrection, PullsLateralOffsetAndHeadingTowardTheTruth) {
  const Pose2 truth{0.0, 0.0, 0.02};
  Rng rng(9);
  std::vector<Particle> ps;
  for (int i = 0; i < 500; ++i)
    ps.push_back({0.02 * rng.Normal(), 0.03 + 0.03 * rng.Normal(), 0.05 * rng.Normal(), 1.0 / 500});
  const ParticleCloud cur(std::move(ps));
  // Two beams on the wall side (§3.4), at ±30° from the left.
  RangeScan scan;
  for (double b : {kPi / 2 - 0.5, kPi / 2 + 0.5})
    scan.readings.push_back({b, ExpectedRange(truth, b, kWallAtY05, 1.0), true});
  scan.readings.push_back({0.0, 0.0, false});  // a miss is ignored
  std::vector<double> lw(500, 0.0);
  AddRangeLogWeights(cur, scan, kWallAtY05, 0.01, 1.0, 0.0, lw);
  const ParticleCloud out = LowVarianceResample(cur, NormalizeLogWeights(lw), rng.Uniform());
  EXPECT_LT(std::abs(out.Estimate().y - truth.y), 0.01);
  EXPECT_LT(std::abs(out.Estimate().theta - truth.theta), 0.02);
  EXPECT_LT(out.PositionCovariance()(1, 1), 0.1 * cur.PositionCovariance()(1, 1));
}

TEST(RangeCorrection, GateIgnoresReadingsOfSomethingElseThanTheWall) {
  // A chair leg 0.25 m in front of the wall: with the gate the reading changes no weight, without
  // it the cloud is dragged toward poses that would see the wall that near.
  const Pose2 truth{0.0, 0.0, 0.0};
  Rng rng(4);
  std::vector<Particle> ps;
  for (int i = 0; i < 300; ++i) ps.push_back({0.02 * rng.Normal(), 0.02 * rng.Normal(), 0.05 * rng.Normal(), 1.0 / 300});
  const ParticleCloud cur(std::move(ps));
  RangeScan scan;
  scan.readings.push_back({kPi / 2 - 0.5, ExpectedRange(truth, kPi / 2 - 0.5, kWallAtY05, 1.0) - 0.25, true});
  std::vector<double> gated(300, 0.0), open(300, 0.0);
  AddRangeLogWeights(cur, scan, kWallAtY05, 0.01, 1.0, 0.05, gated);
  AddRangeLogWeights(cur, scan, kWallAtY05, 0.01, 1.0, 0.0, open);
  for (double v : gated) EXPECT_EQ(v, 0.0);
  const ParticleCloud dragged = LowVarianceResample(cur, NormalizeLogWeights(open), rng.Uniform());
  EXPECT_GT(std::abs(dragged.Estimate().y - cur.Estimate().y) + std::abs(dragged.Estimate().theta - cur.Estimate().theta), 0.02);
  // A reading within the gate still corrects.
  RangeScan near;
  near.readings.push_back({kPi / 2 - 0.5, ExpectedRange({0.0, 0.02, 0.0}, kPi / 2 - 0.5, kWallAtY05, 1.0), true});
  std::vector<double> lw(300, 0.0);
  AddRangeLogWeights(cur, near, kWallAtY05, 0.01, 1.0, 0.05, lw);
  EXPECT_GT(*std::max_element(lw.begin(), lw.end()) - *std::min_element(lw.begin(), lw.end()), 1.0);
}

}  // namespace
}  // namespace meander::localization
