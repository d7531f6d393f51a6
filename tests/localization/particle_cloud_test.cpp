#include "meander/localization/particle_cloud.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::localization {
namespace {

TEST(ParticleCloud, EstimateUsesCircularMeanAcrossTheWrap) {
  // Headings ±(π − 0.1): the arithmetic mean would be 0, the circular mean is π.
  const ParticleCloud c({{0.0, 0.0, kPi - 0.1, 0.5}, {2.0, 4.0, -kPi + 0.1, 0.5}});
  const Pose2 e = c.Estimate();
  EXPECT_NEAR(e.x, 1.0, 1e-12);
  EXPECT_NEAR(e.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(e.theta), kPi, 1e-12);
}

TEST(ParticleCloud, WeightedEstimateAndCovariance) {
  const ParticleCloud c({{0.0, 0.0, 0.0, 0.25}, {1.0, 0.0, 0.0, 0.75}});
  EXPECT_NEAR(c.Estimate().x, 0.75, 1e-12);
  const Eigen::Matrix2d cov = c.PositionCovariance();
  EXPECT_NEAR(cov(0, 0), 0.25 * 0.75, 1e-12);
  EXPECT_NEAR(cov(1, 1), 0.0, 1e-12);
  EXPECT_EQ(c.EllipseArea(), 0.0);  // degenerate: a line has no area
  const ParticleCloud sq({{1, 1, 0, 0.25}, {-1, 1, 0, 0.25}, {1, -1, 0, 0.25}, {-1, -1, 0, 0.25}});
  EXPECT_NEAR(sq.EllipseArea(), kPi, 1e-12);  // unit variances: the unit circle
}

TEST(ParticleCloud, AtPoseAndHeadingSpread) {
  const ParticleCloud c = ParticleCloud::AtPose({1.0, 2.0, 0.5}, 100);
  ASSERT_EQ(c.size(), 100);
  EXPECT_DOUBLE_EQ(c[7].w, 0.01);
  EXPECT_NEAR(c.HeadingSpread(), 0.0, 1e-7);
  const ParticleCloud two({{0, 0, 0.1, 0.5}, {0, 0, -0.1, 0.5}});
  EXPECT_NEAR(two.HeadingSpread(), std::sqrt(-2.0 * std::log(std::cos(0.1))), 1e-12);
}

TEST(ParticleCloud, NormalizeWeightsFallsBackToUniform) {
  ParticleCloud c({{0, 0, 0, 0.0}, {0, 0, 0, 0.0}});
  c.NormalizeWeights();
  EXPECT_DOUBLE_EQ(c[0].w, 0.5);
  ParticleCloud d({{0, 0, 0, 1.0}, {0, 0, 0, 3.0}});
  d.NormalizeWeights();
  EXPECT_DOUBLE_EQ(d[1].w, 0.75);
}

}  // namespace
}  // namespace meander::localization
