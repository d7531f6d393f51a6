// The prediction step (paper §3.2) against its own theory: the motion model's geometry, the
// Jacobian against finite differences, and the sampled covariance against F C Fᵀ.

#include "meander/localization/odometry_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"

namespace meander::localization {
namespace {

constexpr double kAxle = 0.309;

TEST(DiffDriveMotion, StraightTurnAndArc) {
  const Pose2 p = DiffDriveMotion({1.0, 2.0, kPi / 2}, 0.1, 0.1, kAxle);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.1, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);

  // Turn on the spot: wheels ±d turn by 2d / b, position unchanged.
  const Pose2 t = DiffDriveMotion({0.0, 0.0, 0.0}, -0.01, 0.01, kAxle);
  EXPECT_NEAR(t.x, 0.0, 1e-12);
  EXPECT_NEAR(t.y, 0.0, 1e-12);
  EXPECT_NEAR(t.theta, 0.02 / kAxle, 1e-12);

  // Many small steps on a constant-curvature arc approach the exact circle (the midpoint rule
  // moves along the chord: a relative length error of Δθ²/24 a step).
  Pose2 a{0.0, 0.0, 0.0};
  const double dl = 0.0099, dr = 0.0101;  // radius R = b (dr + dl) / (2 (dr - dl))
  for (int i = 0; i < 1000; ++i) a = DiffDriveMotion(a, dl, dr, kAxle);
  const double radius = kAxle * (dr + dl) / (2.0 * (dr - dl));
  const double phi = 1000 * (dr - dl) / kAxle;
  EXPECT_NEAR(a.x, radius * std::sin(phi), 1e-6);
  EXPECT_NEAR(a.y, radius * (1.0 - std::cos(phi)), 1e-6);
  EXPECT_NEAR(AngleDiff(a.theta, phi), 0.0, 1e-12);
}

TEST(DiffDriveJacobian, MatchesFiniteDifferences) {
  const Pose2 p{0.3, -0.2, 2.5};
  const double dl = 0.008, dr = 0.013, h = 1e-7;
  const auto f = DiffDriveJacobian(p, dl, dr, kAxle);
  const Pose2 pl = DiffDriveMotion(p, dl + h, dr, kAxle), ml = DiffDriveMotion(p, dl - h, dr, kAxle);
  const Pose2 pr = DiffDriveMotion(p, dl, dr + h, kAxle), mr = DiffDriveMotion(p, dl, dr - h, kAxle);
  EXPECT_NEAR(f(0, 0), (pl.x - ml.x) / (2 * h), 1e-7);
  EXPECT_NEAR(f(1, 0), (pl.y - ml.y) / (2 * h), 1e-7);
  EXPECT_NEAR(f(2, 0), AngleDiff(pl.theta, ml.theta) / (2 * h), 1e-7);
  EXPECT_NEAR(f(0, 1), (pr.x - mr.x) / (2 * h), 1e-7);
  EXPECT_NEAR(f(1, 1), (pr.y - mr.y) / (2 * h), 1e-7);
  EXPECT_NEAR(f(2, 1), AngleDiff(pr.theta, mr.theta) / (2 * h), 1e-7);
}

TEST(PredictCloud, SampleCovarianceMatchesFCFt) {
  // §3.2: x = (F C^½) z + x' has covariance F C Fᵀ. Large wheel distances make the noise
  // visible; N samples give every entry a standard error sqrt((S_aa S_bb + S_ab²) / N).
  const int n = 40000;
  const Pose2 start{0.5, 1.0, 0.7};
  const double dl = 0.08, dr = 0.12, k_odo = 0.006;
  ParticleCloud cloud = ParticleCloud::AtPose(start, n);
  Rng rng(123);
  std::vector<double> z(2 * n);
  for (double& v : z) v = rng.Normal();
  PredictCloud(cloud, dl, dr, k_odo, kAxle, z);

  const Eigen::Matrix<double, 3, 2> f = DiffDriveJacobian(start, dl, dr, kAxle);
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  c(0, 0) = k_odo * dl;
  c(1, 1) = k_odo * dr;
  const Eigen::Matrix3d expected = f * c * f.transpose();
  const Pose2 mean_expected = DiffDriveMotion(start, dl, dr, kAxle);

  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Particle& p : cloud.particles())
    mean += Eigen::Vector3d(p.x, p.y, AngleDiff(p.theta, mean_expected.theta));
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Particle& p : cloud.particles()) {
    const Eigen::Vector3d d =
        Eigen::Vector3d(p.x, p.y, AngleDiff(p.theta, mean_expected.theta)) - mean;
    cov += d * d.transpose();
  }
  cov /= (n - 1);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mean(a), (Eigen::Vector3d(mean_expected.x, mean_expected.y, 0.0))(a),
                5.0 * std::sqrt(expected(a, a) / n))
        << "mean component " << a;
    for (int b = 0; b < 3; ++b) {
      const double se =
          std::sqrt((expected(a, a) * expected(b, b) + expected(a, b) * expected(a, b)) / n);
      EXPECT_NEAR(cov(a, b), expected(a, b), 5.0 * se) << "covariance (" << a << ", " << b << ")";
    }
  }
  // The comparison is not vacuous: the θ variance is k(|dl| + |dr|) / b², far above its error.
  EXPECT_GT(expected(2, 2), 20.0 * std::sqrt(2.0 / n) * expected(2, 2));
}

TEST(PredictCloud, ZeroGainIsDeterministicMotion) {
  ParticleCloud cloud = ParticleCloud::AtPose({0.0, 0.0, 0.0}, 5);
  std::vector<double> z(10, 1.5);
  PredictCloud(cloud, 0.01, 0.012, 0.0, kAxle, z);
  const Pose2 expected = DiffDriveMotion({0.0, 0.0, 0.0}, 0.01, 0.012, kAxle);
  for (const Particle& p : cloud.particles()) {
    EXPECT_DOUBLE_EQ(p.x, expected.x);
    EXPECT_DOUBLE_EQ(p.y, expected.y);
    EXPECT_DOUBLE_EQ(p.theta, expected.theta);
    EXPECT_DOUBLE_EQ(p.w, 0.2);
  }
}

}  // namespace
}  // namespace meander::localization
