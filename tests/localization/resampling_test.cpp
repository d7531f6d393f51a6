// Low-variance resampling (Thrun et al. p. 110; paper §3.5): size, unbiasedness and the
// low-variance property, and the log-sum-exp normalisation.

#include "meander/localization/resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "meander/core/random.hpp"

namespace meander::localization {
namespace {

TEST(NormalizeLogWeights, HugeAndTinyLogWeights) {
  const std::vector<double> lw{600.0, 600.0 + std::log(3.0), -HUGE_VAL, -1e6};
  const std::vector<double> w = NormalizeLogWeights(lw);
  EXPECT_NEAR(w[0], 0.25, 1e-12);
  EXPECT_NEAR(w[1], 0.75, 1e-12);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_EQ(w[3], 0.0);
}

TEST(NormalizeLogWeights, NothingFiniteGivesUniform) {
  const std::vector<double> w = NormalizeLogWeights(std::vector<double>{-HUGE_VAL, NAN, -HUGE_VAL});
  for (double x : w) EXPECT_NEAR(x, 1.0 / 3.0, 1e-15);
}

TEST(LowVarianceResample, KeepsSizeAndResetsWeights) {
  std::vector<Particle> ps;
  for (int i = 0; i < 100; ++i) ps.push_back({double(i), 0.0, 0.0, 0.01});
  const ParticleCloud cloud(ps);
  std::vector<double> w(100, 0.0);
  w[3] = 0.5;
  w[97] = 0.5;
  const ParticleCloud out = LowVarianceResample(cloud, w, 0.999);
  ASSERT_EQ(out.size(), 100);
  int n3 = 0, n97 = 0;
  for (const Particle& p : out.particles()) {
    EXPECT_DOUBLE_EQ(p.w, 0.01);
    n3 += p.x == 3.0;
    n97 += p.x == 97.0;
  }
  EXPECT_EQ(n3, 50);
  EXPECT_EQ(n97, 50);
}

TEST(LowVarianceResample, UnbiasedAndLowVariance) {
  // Expected copies of particle i = M w_i; systematic resampling gives each particle either
  // floor(M w_i) or ceil(M w_i) copies in every single draw.
  const int m = 10, trials = 4000;
  Rng wr(77);
  std::vector<double> w(m);
  for (double& x : w) x = wr.Uniform() * wr.Uniform();
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  for (double& x : w) x /= sum;
  Rng rng(78);
  std::vector<double> mean(m, 0.0);
  for (int t = 0; t < trials; ++t) {
    std::vector<int> copies(m, 0);
    for (int i : LowVarianceIndices(w, rng.Uniform())) ++copies[static_cast<size_t>(i)];
    for (int i = 0; i < m; ++i) {
      const double e = m * w[static_cast<size_t>(i)];
      EXPECT_GE(copies[static_cast<size_t>(i)], std::floor(e) - 1e-9) << "trial " << t;
      EXPECT_LE(copies[static_cast<size_t>(i)], std::ceil(e) + 1e-9) << "trial " << t;
      mean[static_cast<size_t>(i)] += copies[static_cast<size_t>(i)];
    }
  }
  for (int i = 0; i < m; ++i) {
    // Each count's standard deviation is at most 0.5: a standard error of 0.5/sqrt(trials).
    EXPECT_NEAR(mean[static_cast<size_t>(i)] / trials, m * w[static_cast<size_t>(i)],
                5.0 * 0.5 / std::sqrt(double(trials)))
        << "particle " << i;
  }
}

TEST(LowVarianceResample, WeightsSummingSlightlyBelowOneStayInRange) {
  const std::vector<double> w{0.3, 0.3, 0.4 - 1e-12};
  const std::vector<int> idx = LowVarianceIndices(w, 1.0 - 1e-16);
  ASSERT_EQ(idx.size(), 3u);
  EXPECT_EQ(idx.back(), 2);
}

}  // namespace
}  // namespace meander::localization
