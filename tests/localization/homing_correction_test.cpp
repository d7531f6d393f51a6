// Homing corrections (paper §3.3, eqs. 3–7): the log-space weights against the direct formula,
// and the effect of perfect measurements on a cloud.

#include "meander/localization/homing_correction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/localization/resampling.hpp"

namespace meander::localization {
namespace {

ParticleCloud GaussianCloud(const Pose2& mean, double sd_xy, double sd_theta, int n, Rng& rng) {
  std::vector<Particle> ps;
  for (int i = 0; i < n; ++i)
    ps.push_back({mean.x + sd_xy * rng.Normal(), mean.y + sd_xy * rng.Normal(),
                  WrapAngle(mean.theta + sd_theta * rng.Normal()), 1.0 / n});
  return ParticleCloud(std::move(ps));
}

// The perfect measurement from the true current pose to the true landmark pose (DESIGN.md §3).
homing::HomingMeasurement Perfect(const Pose2& current, const Pose2& landmark) {
  homing::HomingMeasurement m;
  m.valid = true;
  m.home_angle = WrapAngle(std::atan2(landmark.y - current.y, landmark.x - current.x) - current.theta);
  m.compass = WrapAngle(landmark.theta - current.theta);
  return m;
}

// Eq. (6) literally, with atan2, in long double: e^600 fits (its range reaches e^11356).
long double DirectLogWeight(const Particle& p, const ParticleCloud& lm,
                            const homing::HomingMeasurement& m, double kh, double kc, HomingCue cue) {
  long double sum = 0.0L;
  for (const Particle& q : lm.particles()) {
    const double dc = (p.theta + m.compass) - q.theta;
    const double dh = (p.theta + m.home_angle) - std::atan2(q.y - p.y, q.x - p.x);
    long double v = 1.0L;
    if (cue != HomingCue::kCompass) v *= std::exp(static_cast<long double>(kh * std::cos(dh)));
    if (cue != HomingCue::kHomeVector) v *= std::exp(static_cast<long double>(kc * std::cos(dc)));
    sum += v;
  }
  return std::log(sum);
}

TEST(HomingLogWeights, EqualDirectFormulaForEveryCue) {
  Rng rng(7);
  const ParticleCloud cur = GaussianCloud({0.0, 0.0, 0.2}, 0.1, 0.2, 30, rng);
  const ParticleCloud lm = GaussianCloud({0.5, 0.3, 3.0}, 0.05, 0.1, 25, rng);
  homing::HomingMeasurement m{true, 0.6, 2.7, 0.0};
  for (HomingCue cue : {HomingCue::kCompass, HomingCue::kHomeVector, HomingCue::kBoth}) {
    for (double kappa : {2.0, 100.0}) {
      std::vector<double> lw(30, 0.0);
      AddHomingLogWeights(cur, {m, &lm, cue}, kappa, kappa, lw);
      for (int i = 0; i < cur.size(); ++i) {
        const long double d = DirectLogWeight(cur[i], lm, m, kappa, kappa, cue);
        EXPECT_NEAR(lw[static_cast<size_t>(i)], static_cast<double>(d), 1e-9 * (1.0 + std::abs(double(d))))
            << "particle " << i << " cue " << int(cue) << " kappa " << kappa;
      }
    }
  }
}

TEST(HomingLogWeights, SuperpositionOfThreeLandmarksAtKappa400StaysFiniteAndExact) {
  // σ = 0.05 rad (κ = 400): the direct product over three landmarks reaches e^2400, far beyond
  // double range (e^709); at κ = 100 it is e^600, just inside.
  Rng rng(11);
  const ParticleCloud cur = GaussianCloud({1.0, 0.0, 0.0}, 0.02, 0.02, 100, rng);
  std::vector<ParticleCloud> lms;
  for (double x : {0.7, 1.0, 1.3}) lms.push_back(GaussianCloud({x, 0.3, kPi}, 0.01, 0.01, 100, rng));
  std::vector<LandmarkMeasurement> ms;
  for (const ParticleCloud& l : lms) ms.push_back({Perfect({1.0, 0.0, 0.0}, l.Estimate()), &l, HomingCue::kBoth});
  const double kappa = 400.0;
  const std::vector<double> lw = HomingLogWeights(cur, ms, kappa, kappa);
  EXPECT_TRUE(std::isinf(std::exp(lw[0])));  // what a direct double computation would give
  std::vector<long double> direct(100, 0.0L);
  for (int i = 0; i < 100; ++i) {
    for (const LandmarkMeasurement& m : ms)
      direct[static_cast<size_t>(i)] += DirectLogWeight(cur[i], *m.landmark, m.measurement, kappa, kappa, m.cue);
    ASSERT_TRUE(std::isfinite(lw[static_cast<size_t>(i)]));
    EXPECT_NEAR(lw[static_cast<size_t>(i)], static_cast<double>(direct[static_cast<size_t>(i)]), 1e-9 * 2400);
  }
  // Normalised weights agree too (they are what the resampling sees).
  const std::vector<double> w = NormalizeLogWeights(lw);
  long double mx = direct[0];
  for (long double d : direct) mx = std::max(mx, d);
  long double s = 0.0L;
  for (long double d : direct) s += std::exp(d - mx);
  for (int i = 0; i < 100; ++i)
    EXPECT_NEAR(w[static_cast<size_t>(i)], static_cast<double>(std::exp(direct[static_cast<size_t>(i)] - mx) / s), 1e-9);
}

TEST(HomingLogWeights, DuplicatedLandmarkParticlesCountWithTheirMultiplicity) {
  // A resampled landmark cloud holds runs of copies; they are evaluated once and counted.
  Rng rng(13);
  const ParticleCloud cur = GaussianCloud({0.0, 0.0, 0.1}, 0.05, 0.1, 40, rng);
  const ParticleCloud base = GaussianCloud({0.4, 0.3, 3.0}, 0.05, 0.1, 10, rng);
  std::vector<Particle> runs, interleaved;
  for (int k = 0; k < 10; ++k)
    for (int c = 0; c <= k; ++c) runs.push_back(base[k]);  // 1, 2, ..., 10 copies: 55 particles
  for (int c = 0; c < 10; ++c)
    for (int k = c; k < 10; ++k) interleaved.push_back(base[k]);  // same multiset, no runs
  const ParticleCloud a(runs), b(interleaved);
  const homing::HomingMeasurement m{true, 0.7, 2.9, 0.0};
  std::vector<double> la(40, 0.0), lb(40, 0.0);
  AddHomingLogWeights(cur, {m, &a, HomingCue::kBoth}, 100.0, 100.0, la);
  AddHomingLogWeights(cur, {m, &b, HomingCue::kBoth}, 100.0, 100.0, lb);
  for (int i = 0; i < 40; ++i) {
    const double d = static_cast<double>(DirectLogWeight(cur[i], a, m, 100.0, 100.0, HomingCue::kBoth));
    EXPECT_NEAR(la[static_cast<size_t>(i)], d, 1e-9 * (1.0 + std::abs(d))) << i;
    EXPECT_NEAR(la[static_cast<size_t>(i)], lb[static_cast<size_t>(i)], 1e-12 * (1.0 + std::abs(d))) << i;
  }
}

TEST(HomingLogWeights, InvalidMeasurementAddsNothing) {
  Rng rng(3);
  const ParticleCloud cur = GaussianCloud({0, 0, 0}, 0.1, 0.1, 10, rng);
  const ParticleCloud lm = GaussianCloud({1, 0, 0}, 0.1, 0.1, 10, rng);
  std::vector<double> lw(10, 1.5);
  AddHomingLogWeights(cur, {homing::HomingMeasurement{}, &lm, HomingCue::kBoth}, 100, 100, lw);
  for (double v : lw) EXPECT_EQ(v, 1.5);
}

TEST(HomingLogWeights, OutlierMixtureMatchesItsFormula) {
  // w_i = (1 - eps) (1/N) sum_j p_ij / Z + eps / (2 pi)^k, Z = prod (2 pi I0(kappa)), k cues.
  Rng rng(17);
  const ParticleCloud cur = GaussianCloud({0.0, 0.0, 0.2}, 0.1, 0.2, 30, rng);
  const ParticleCloud lm = GaussianCloud({0.5, 0.3, 3.0}, 0.05, 0.1, 25, rng);
  const homing::HomingMeasurement m{true, 0.6, 2.7, 0.0};
  const double eps = 0.05;
  for (HomingCue cue : {HomingCue::kCompass, HomingCue::kHomeVector, HomingCue::kBoth}) {
    for (double kappa : {2.0, 100.0}) {
      std::vector<double> lw(30, 0.0);
      AddHomingLogWeights(cur, {m, &lm, cue}, kappa, kappa, lw, eps);
      const int k = cue == HomingCue::kBoth ? 2 : 1;
      const long double log_z = k * std::log(2.0L * kPi * std::cyl_bessel_i(0.0L, static_cast<long double>(kappa)));
      for (int i = 0; i < cur.size(); ++i) {
        const long double in = std::exp(DirectLogWeight(cur[i], lm, m, kappa, kappa, cue) - log_z) / lm.size();
        const long double want = std::log((1.0L - eps) * in + eps / std::pow(2.0L * kPi, k));
        EXPECT_NEAR(lw[static_cast<size_t>(i)], static_cast<double>(want), 1e-9 * (1.0 + std::abs(double(want))))
            << "particle " << i << " cue " << int(cue) << " kappa " << kappa;
      }
    }
  }
}

TEST(HomingLogWeights, OutlierMixtureLeavesAWildResultAlmostWithoutWeight) {
  // A compass 1.5 rad off every particle's prediction: eq. 6 at kappa = 100 still ranks the
  // particles by it (the cloud's edge toward the outlier takes all the weight); the mixture
  // leaves them nearly even. A consistent result is used as before.
  Rng rng(19);
  const Pose2 truth{1.0, 0.0, 0.0};
  const ParticleCloud cur = GaussianCloud(truth, 0.03, 0.05, 100, rng);
  const ParticleCloud lm = GaussianCloud({1.0, 0.3, kPi}, 0.005, 0.005, 100, rng);
  homing::HomingMeasurement wild = Perfect(truth, lm.Estimate());
  wild.compass = WrapAngle(wild.compass + 1.5);
  const std::vector<LandmarkMeasurement> ms{{wild, &lm, HomingCue::kBoth}};
  auto max_weight = [](const std::vector<double>& lw) {
    const std::vector<double> w = NormalizeLogWeights(lw);
    return *std::max_element(w.begin(), w.end());
  };
  EXPECT_GT(max_weight(HomingLogWeights(cur, ms, 100.0, 100.0)), 0.2);
  EXPECT_LT(max_weight(HomingLogWeights(cur, ms, 100.0, 100.0, 0.05)), 0.02);
  const std::vector<LandmarkMeasurement> good{{Perfect(truth, lm.Estimate()), &lm, HomingCue::kBoth}};
  const std::vector<double> w0 = NormalizeLogWeights(HomingLogWeights(cur, good, 100.0, 100.0));
  const std::vector<double> w1 = NormalizeLogWeights(HomingLogWeights(cur, good, 100.0, 100.0, 0.05));
  double diff = 0.0;
  for (size_t i = 0; i < w0.size(); ++i) diff += std::abs(w0[i] - w1[i]);
  EXPECT_LT(diff, 0.1);  // total variation between the two weightings
}

// One correction with resampling, as the filter does it.
ParticleCloud Correct(const ParticleCloud& cur, std::span<const LandmarkMeasurement> ms, Rng& rng) {
  const std::vector<double> w = NormalizeLogWeights(HomingLogWeights(cur, ms, 100.0, 100.0));
  return LowVarianceResample(cur, w, rng.Uniform());
}

TEST(HomingCorrection, PerfectMeasurementsPullTheCloudTowardTheTruth) {
  // The robot on its second lane, the previous lane 0.3 m to its left, driven the other way.
  const Pose2 truth{1.0, 0.0, 0.0};
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Rng rng(seed);
    // The belief is off by (+0.04, -0.03, +0.06) with spread to cover the truth.
    const ParticleCloud cur = GaussianCloud({1.04, -0.03, 0.06}, 0.04, 0.05, 100, rng);
    std::vector<ParticleCloud> lms;
    for (double x : {0.7, 1.0, 1.3}) lms.push_back(GaussianCloud({x, 0.3, kPi}, 0.005, 0.005, 100, rng));
    std::vector<LandmarkMeasurement> ms;
    for (const ParticleCloud& l : lms) ms.push_back({Perfect(truth, l.Estimate()), &l, HomingCue::kBoth});
    const Pose2 before = cur.Estimate();
    const Pose2 after = Correct(cur, ms, rng).Estimate();
    // One correction is a Bayesian compromise between the prior and σ = 0.1 rad measurements:
    // it moves the estimate a good part of the way, not all of it.
    EXPECT_LT(after.DistanceTo(truth), 0.8 * before.DistanceTo(truth)) << "seed " << seed;
    EXPECT_LT(std::abs(after.theta), 0.8 * std::abs(before.theta)) << "seed " << seed;
    const Eigen::Vector2d moved = after.position() - before.position();
    const Eigen::Vector2d wanted = truth.position() - before.position();
    EXPECT_GT(moved.dot(wanted), 0.5 * moved.norm() * wanted.norm()) << "seed " << seed;
  }
}

TEST(HomingCorrection, CompassOnlyFixesHeadingNotPosition) {
  const Pose2 truth{1.0, 0.0, 0.0};
  for (uint64_t seed : {21u, 22u, 23u}) {
    Rng rng(seed);
    // Many particles so that position statistics of the resampled cloud are stable.
    const ParticleCloud cur = GaussianCloud({1.0, 0.0, 0.15}, 0.05, 0.3, 2000, rng);
    const ParticleCloud lm = GaussianCloud({1.9, 0.3, kPi}, 0.01, 0.01, 100, rng);
    const std::vector<LandmarkMeasurement> ms{{Perfect(truth, lm.Estimate()), &lm, HomingCue::kCompass}};
    const ParticleCloud out = Correct(cur, ms, rng);
    // Heading: from 0.3 rad spread and 0.15 off to about σ_C = 0.1 around the truth.
    EXPECT_LT(out.HeadingSpread(), 0.13) << "seed " << seed;
    EXPECT_LT(std::abs(out.Estimate().theta), 0.03) << "seed " << seed;
    // Position: the compass says nothing about it; the spread stays (resampling alone only
    // thins it a little) and the mean does not move beyond sampling noise.
    const Eigen::Matrix2d cb = cur.PositionCovariance(), ca = out.PositionCovariance();
    EXPECT_GT(ca(0, 0), 0.7 * cb(0, 0)) << "seed " << seed;
    EXPECT_GT(ca(1, 1), 0.7 * cb(1, 1)) << "seed " << seed;
    EXPECT_LT((out.Estimate().position() - cur.Estimate().position()).norm(), 0.01) << "seed " << seed;
  }
}

TEST(HomingCorrection, HomeVectorOnlyConstrainsTheBearing) {
  // A single home vector to a landmark straight ahead pins the lateral offset but not the
  // distance along the bearing.
  const Pose2 truth{0.0, 0.0, 0.0};
  Rng rng(31);
  const ParticleCloud cur = GaussianCloud({0.0, 0.0, 0.0}, 0.05, 0.0, 2000, rng);
  // At 0.3 m, σ_H = 0.1 rad is a lateral σ of 0.03 m: posterior variance 0.26 of the prior.
  const ParticleCloud lm = GaussianCloud({0.3, 0.0, 0.0}, 0.001, 0.001, 100, rng);
  const std::vector<LandmarkMeasurement> ms{{Perfect(truth, lm.Estimate()), &lm, HomingCue::kHomeVector}};
  const ParticleCloud out = Correct(cur, ms, rng);
  const Eigen::Matrix2d ca = out.PositionCovariance(), cb = cur.PositionCovariance();
  EXPECT_LT(ca(1, 1), 0.45 * cb(1, 1));  // across the bearing: shrinks
  EXPECT_GT(ca(0, 0), 0.7 * cb(0, 0));  // along it: stays
}

}  // namespace
}  // namespace meander::localization
