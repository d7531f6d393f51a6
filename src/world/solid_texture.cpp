#include "meander/world/solid_texture.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "fft.hpp"
#include "meander/core/error.hpp"
#include "meander/core/random.hpp"

namespace meander::world {

SolidTexture::SolidTexture(const TextureSpec& spec, int grid_size) : spec_(spec) {
  if (spec.kind != "pink" && spec.kind != "uniform")
    throw InputError("", "texture.kind", "unknown texture kind '" + spec.kind + "' (allowed: pink, uniform)");
  if (!(spec.scale > 0.0 && spec.scale <= 100.0))
    throw InputError("", "texture.scale", "must be in (0, 100] m, got " + std::to_string(spec.scale));
  if (!(spec.contrast >= 0.0 && spec.contrast <= 10.0))
    throw InputError("", "texture.contrast", "must be in [0, 10], got " + std::to_string(spec.contrast));
  if (!internal::IsPowerOfTwo(grid_size) || grid_size < 8 || grid_size > 256)
    throw InputError("", "renderer.texture_grid", "must be a power of two in [8, 256], got " + std::to_string(grid_size));
  uniform_ = spec.kind == "uniform";
  n_ = grid_size;
  if (uniform_) return;

  Rng rng = Rng::ForPurpose(spec.seed, "solid_texture");
  const size_t n = size_t(n_), total = n * n * n;
  std::vector<std::complex<double>> cube(total);
  for (auto& c : cube) c = {rng.Normal(), 0.0};
  internal::Fft3d(cube, n_, /*inverse=*/false);
  // Amplitude filter |f|^(-3/2) (see the header: 1/f on every planar slice); DC removed so the
  // mean grey is exactly kMeanGrey.
  auto signed_k = [&](size_t k) { return k <= n / 2 ? double(k) : double(k) - double(n); };
  // Trilinear sampling multiplies the spectrum by sinc^2 per axis (the tent kernel's transform),
  // which would steepen the slope towards the grid's Nyquist frequency; divide it out in advance.
  auto tent_gain = [&](double k) {
    const double x = std::numbers::pi * k / double(n);
    return k == 0.0 ? 1.0 : (std::sin(x) / x) * (std::sin(x) / x);
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      for (size_t k = 0; k < n; ++k) {
        const double fi = signed_k(i), fj = signed_k(j), fk = signed_k(k);
        const double f2 = fi * fi + fj * fj + fk * fk;
        const double tent = tent_gain(fi) * tent_gain(fj) * tent_gain(fk);
        cube[(i * n + j) * n + k] *= f2 > 0.0 ? std::pow(f2, -0.75) / tent : 0.0;
      }
  internal::Fft3d(cube, n_, /*inverse=*/true);
  double sum2 = 0.0;
  for (const auto& c : cube) sum2 += c.real() * c.real();
  const double stddev = std::sqrt(sum2 / double(total));
  // Two layers add their variances: each gets kStdGrey/sqrt(2) so the sum has about kStdGrey.
  const double gain = stddev > 0.0 ? spec.contrast * kStdGrey / std::numbers::sqrt2 / stddev : 0.0;
  grid_.resize(total);
  for (size_t i = 0; i < total; ++i) grid_[i] = static_cast<float>(cube[i].real() * gain);

  // Layer 1 has period 2*scale (its coarsest features are about `scale` across); layer 2 is
  // rotated by a seeded angle about the vertical and shrunk by the golden ratio.
  const double voxel1 = 2.0 * spec.scale / double(n_);
  const double voxel2 = voxel1 / std::numbers::phi;
  inv_voxel1_ = 1.0 / voxel1;
  inv_voxel2_ = 1.0 / voxel2;
  const double angle = rng.Uniform(0.0, 2.0 * std::numbers::pi);
  c2_ = std::cos(angle);
  s2_ = std::sin(angle);
  for (double& o : off1_) o = rng.Uniform(0.0, double(n_));
  for (double& o : off2_) o = rng.Uniform(0.0, double(n_));
}

}  // namespace meander::world
