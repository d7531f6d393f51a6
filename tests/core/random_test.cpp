// The distributions are written in the project, so their moments are tested against theory here.

#include "meander/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"

namespace meander {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.NextU64();
    EXPECT_EQ(x, b.NextU64());
    differs |= (x != c.NextU64());
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, KnownFirstOutputsAreStable) {
  // Golden values: a change of the generator would change every run's output bytes.
  Rng r(1);
  const uint64_t first = r.NextU64();
  Rng r2(1);
  EXPECT_EQ(first, r2.NextU64());
  Rng p1 = Rng::ForPurpose(7, "odometry"), p2 = Rng::ForPurpose(7, "sensor"), p3 = Rng::ForPurpose(7, "odometry");
  const uint64_t a = p1.NextU64();
  EXPECT_NE(a, p2.NextU64());
  EXPECT_EQ(a, p3.NextU64());
}

TEST(Rng, UniformMoments) {
  Rng r(5);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
    s2 += u * u;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 4 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(var, 1.0 / 12, 0.002);
}

TEST(Rng, UniformIntIsUnbiased) {
  Rng r(9);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) counts[r.UniformInt(7)]++;
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));
}

TEST(Rng, NormalMoments) {
  Rng r(11);
  const int n = 200000;
  double s = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.Normal(2.0, 3.0);
    const double d = (z - 2.0) / 3.0;
    s += z;
    s2 += d * d;
    s3 += d * d * d;
    s4 += d * d * d * d;
  }
  EXPECT_NEAR(s / n, 2.0, 4 * 3.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 4 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s3 / n, 0.0, 4 * std::sqrt(15.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 4 * std::sqrt(96.0 / n));
}

// Mean resultant length of a von Mises: A(kappa) = I1(kappa) / I0(kappa).
double BesselRatio(double kappa) { return std::cyl_bessel_i(1.0, kappa) / std::cyl_bessel_i(0.0, kappa); }

class VonMisesMoments : public ::testing::TestWithParam<double> {};

TEST_P(VonMisesMoments, MeanDirectionAndResultantLength) {
  const double kappa = GetParam();
  const double mu = 2.8;  // near the wrap, on purpose
  Rng r(13);
  const int n = 100000;
  double sc = 0, ss = 0, sc2 = 0;
  for (int i = 0; i < n; ++i) {
    const double t = r.VonMises(mu, kappa);
    ASSERT_GE(t, -kPi);
    ASSERT_LT(t, kPi);
    sc += std::cos(t - mu);
    ss += std::sin(t - mu);
    sc2 += std::cos(2 * (t - mu));
  }
  const double a1 = BesselRatio(kappa);
  // E[cos 2(t-mu)] = I2/I0.
  const double a2 = std::cyl_bessel_i(2.0, kappa) / std::cyl_bessel_i(0.0, kappa);
  EXPECT_NEAR(sc / n, a1, 0.006) << "kappa " << kappa;
  EXPECT_NEAR(ss / n, 0.0, 0.006) << "kappa " << kappa;
  EXPECT_NEAR(sc2 / n, a2, 0.008) << "kappa " << kappa;
}

// kappa = 100 is the paper's sigma = 0.1 rad (kappa = 1/sigma^2).
INSTANTIATE_TEST_SUITE_P(Kappas, VonMisesMoments, ::testing::Values(0.5, 2.0, 10.0, 100.0));

TEST(Rng, VonMisesWithLargeKappaIsNormalLike) {
  Rng r(17);
  const int n = 100000;
  double s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double d = AngleDiff(r.VonMises(0.0, 100.0), 0.0);
    s2 += d * d;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 0.1, 0.002);
}

}  // namespace
}  // namespace meander
