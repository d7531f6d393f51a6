#include "meander/world/solid_texture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "meander/core/error.hpp"

namespace meander::world {
namespace {

TextureSpec Pink(uint64_t seed) {
  TextureSpec t;
  t.seed = seed;
  return t;
}

// Naive DFT along one axis of a rows x cols complex array (the test must not share the FFT it checks).
void Dft(std::vector<std::complex<double>>& a, int rows, int cols, bool along_rows) {
  const int n = along_rows ? cols : rows, lines = along_rows ? rows : cols;
  std::vector<std::complex<double>> in(n), out(n), twiddle(n);
  for (int k = 0; k < n; ++k) twiddle[k] = std::polar(1.0, -2.0 * std::numbers::pi * k / n);
  for (int l = 0; l < lines; ++l) {
    auto at = [&](int k) -> std::complex<double>& { return along_rows ? a[size_t(l) * cols + k] : a[size_t(k) * cols + l]; };
    for (int k = 0; k < n; ++k) in[k] = at(k);
    for (int f = 0; f < n; ++f) {
      std::complex<double> s = 0.0;
      for (int k = 0; k < n; ++k) s += in[k] * twiddle[(size_t(f) * k) % n];
      out[f] = s;
    }
    for (int k = 0; k < n; ++k) at(k) = out[k];
  }
}

// Least-squares slope of log(amplitude) over log(frequency) of the radially averaged 2-D
// amplitude spectrum of wall patches (Hann-windowed, amplitudes averaged over the patches),
// over the band [f_lo, f_hi] cycles/m. Patch p is a vertical wall: along x at y = 0.7 p for even
// p, along y at x = 0.9 p for odd p.
double WallSpectrumSlope(const SolidTexture& tex, double spacing, int n, int patches, double f_lo, double f_hi) {
  std::vector<double> amp(n, 0.0), count(n, 0.0);
  for (int patch = 0; patch < patches; ++patch) {
  std::vector<std::complex<double>> a(size_t(n) * n);
  double mean = 0.0;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double u = 0.37 + c * spacing, z = 0.2 + r * spacing;
      const double v = patch % 2 == 0 ? tex.Sample(u, 0.7 * patch, z) : tex.Sample(0.9 * patch, u, z);
      a[size_t(r) * n + c] = v;
      mean += v;
    }
  mean /= double(n) * n;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double wr = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * r / n), wc = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * c / n);
      a[size_t(r) * n + c] = (a[size_t(r) * n + c] - mean) * wr * wc;
    }
  Dft(a, n, n, true);
  Dft(a, n, n, false);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int fr = r <= n / 2 ? r : r - n, fc = c <= n / 2 ? c : c - n;
      const int k = static_cast<int>(std::lround(std::hypot(fr, fc)));
      if (k < n) {
        amp[k] += std::abs(a[size_t(r) * n + c]);
        count[k] += 1.0;
      }
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (int k = 1; k < n; ++k) {
    const double f = k / (n * spacing);
    if (f < f_lo || f > f_hi || count[k] == 0) continue;
    const double x = std::log(f), y = std::log(amp[k] / count[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, m += 1;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

TEST(SolidTexture, SameSeedSameTextureOtherSeedAnother) {
  const SolidTexture a(Pink(42)), b(Pink(42)), c(Pink(43));
  double diff_same = 0.0, diff_other = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double x = 0.013 * i, y = 2.0 - 0.007 * i, z = 0.05 + 0.004 * i;
    diff_same += std::abs(a.Sample(x, y, z) - b.Sample(x, y, z));
    diff_other += std::abs(a.Sample(x, y, z) - c.Sample(x, y, z));
  }
  EXPECT_EQ(diff_same, 0.0);
  EXPECT_GT(diff_other / 500, 10.0);  // independent textures differ by tens of grey levels
}

TEST(SolidTexture, GreyLevelsAroundMiddleGreyWithTheStatedSpread) {
  const SolidTexture t(Pink(9));
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = t.Sample(0.1 + 0.0371 * i, 0.3 + 0.0213 * (i % 97), 0.02 * (i % 131));
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, SolidTexture::kMeanGrey, 8.0);
  EXPECT_NEAR(sd, SolidTexture::kStdGrey, 12.0);
}

TEST(SolidTexture, WallsHaveAOneOverFAmplitudeSpectrum) {
  // Four 1.28 m x 1.28 m wall patches at 1 cm spacing per seed; band 1.5 .. 20 cycles/m (above
  // the patches' lowest frequencies, up to the finer texture layer's Nyquist frequency). For
  // comparison: white noise gives about 0, octave noise with amplitude 1/f per octave about -2.
  double slope_sum = 0.0;
  for (uint64_t seed : {1, 2, 3}) {
    const double slope = WallSpectrumSlope(SolidTexture(Pink(seed)), 0.01, 128, 4, 1.5, 20.0);
    EXPECT_NEAR(slope, -1.0, 0.3) << "seed " << seed;
    slope_sum += slope;
  }
  EXPECT_NEAR(slope_sum / 3, -1.0, 0.25);
}

// A straight line along a wall (what one image row sees): by the same slice argument its 1-D
// amplitude spectrum falls as f^(-1/2) — where the grids' finite bandwidth does not matter yet: a
// line integrates over both transverse frequencies, which the grids cut at their Nyquist
// frequencies (16 and 26 cycles/m), so above ~5 cycles/m it falls faster. Welch average over 16
// Hann-windowed segments of 256 cm, fitted over 1 .. 5 cycles/m.
TEST(SolidTexture, LinesAlongAWallFallAsTheSquareRootOfF) {
  const int n = 256, segments = 16;
  double slope_sum = 0.0;
  for (uint64_t seed : {4, 5}) {
    const SolidTexture tex(Pink(seed));
    std::vector<double> amp(n / 2, 0.0);
    for (int seg = 0; seg < segments; ++seg) {
      std::vector<std::complex<double>> a(n);
      double mean = 0.0;
      for (int i = 0; i < n; ++i) mean += (a[i] = tex.Sample(0.01 * (i + seg * n), 0.83, 0.3 + 0.11 * seg)).real();
      mean /= n;
      for (int i = 0; i < n; ++i) a[i] = (a[i] - mean) * (0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / n));
      Dft(a, 1, n, true);
      for (int k = 1; k < n / 2; ++k) amp[k] += std::abs(a[k]);
    }
    double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
    for (int k = 1; k < n / 2; ++k) {
      const double f = k / (n * 0.01);  // cycles per metre
      if (f < 1.0 || f > 5.0) continue;
      const double x = std::log(f), y = std::log(amp[k]);
      sx += x, sy += y, sxx += x * x, sxy += x * y, m += 1;
    }
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    EXPECT_NEAR(slope, -0.5, 0.25) << "seed " << seed;
    slope_sum += slope;
  }
  EXPECT_NEAR(slope_sum / 2, -0.5, 0.2);
}

TEST(SolidTexture, UniformKindIsFlatAndBadSpecsAreInputErrors) {
  TextureSpec u;
  u.kind = "uniform";
  const SolidTexture t(u);
  EXPECT_EQ(t.Sample(0.1, 0.2, 0.3), SolidTexture::kUniformGrey);
  EXPECT_EQ(t.Sample(5.1, -2.2, 1.3), SolidTexture::kUniformGrey);
  TextureSpec bad;
  bad.kind = "plaid";
  EXPECT_THROW(SolidTexture{bad}, InputError);
  bad = Pink(1);
  bad.scale = 0.0;
  EXPECT_THROW(SolidTexture{bad}, InputError);
  EXPECT_THROW(SolidTexture(Pink(1), 48), InputError);  // not a power of two
}

}  // namespace
}  // namespace meander::world
