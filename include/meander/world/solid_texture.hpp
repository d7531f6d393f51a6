#pragma once
// A seeded solid (3-D) procedural texture for walls and furniture (DESIGN.md §3, §4; paper §5.5,
// Fig. 7: "random patterns with a natural amplitude spectrum (1/f amplitude where f is the
// spatial frequency)"). Sampling it at the 3-D hit point needs no wall parameterisation.
//
// What "1/f" means here: the paper's texture is an image on a wall, and natural images have a
// 2-D amplitude spectrum falling as 1/f. Every wall of ours is a planar slice through a 3-D
// field, and a planar slice of a 3-D Gaussian field with amplitude spectrum |f|^(-3/2) has a
// 2-D amplitude spectrum exactly ∝ 1/|f| (integrate the power |f|^-3 over the normal frequency).
// So the field is synthesised with |f|^(-3/2) in 3-D, and the test checks the 2-D spectrum of a
// wall patch. (A straight line through such a wall then falls as f^(-1/2), as a line through
// any natural image does.)
//
// Construction: white Gaussian noise on a periodic N^3 grid (seeded Rng, stream "solid_texture"),
// filtered in the frequency domain with our own FFT, normalised to unit variance. Sampling is
// trilinear. One periodic grid would repeat every 2*scale metres along a wall, so the texture is
// the sum of two samplings of the grid: one at voxel size 2*scale/N, one rotated about the
// vertical by a seeded angle and shrunk by the golden ratio, with seeded offsets. The two
// periods are incommensurate, so no wall shows an exact repeat; both layers keep vertical lines
// vertical in grid space, which keeps a panorama column's samples in one memory run.
//
// Kind "uniform": a constant grey (textureless walls, for geometry tests and ablations).

#include <cmath>
#include <cstdint>
#include <vector>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

class SolidTexture {
 public:
  static constexpr float kMeanGrey = 128.0f;
  static constexpr float kStdGrey = 40.0f;       // grey-level standard deviation at contrast 1
  static constexpr float kUniformGrey = 200.0f;  // lighter than the 128 ceiling, so edges show

  // grid_size: N, a power of two in [8, 256]; memory 4 N^3 bytes, build time O(N^3 log N)
  // (N = 64: about 1 MB and a few tens of ms). Throws InputError for an unknown kind or a
  // scale/contrast out of range (scale in (0, 100] m, contrast in [0, 10]).
  explicit SolidTexture(const TextureSpec& spec, int grid_size = 64);

  // Grey value at a world point [m], clamped to [0, 255]. Deterministic per seed.
  float Sample(double x, double y, double z) const {
    if (uniform_) return kUniformGrey;
    const double x2 = c2_ * x - s2_ * y, y2 = s2_ * x + c2_ * y;
    const float v = kMeanGrey + Trilinear(x * inv_voxel1_ + off1_[0], y * inv_voxel1_ + off1_[1],
                                          z * inv_voxel1_ + off1_[2]) +
                    Trilinear(x2 * inv_voxel2_ + off2_[0], y2 * inv_voxel2_ + off2_[1],
                              z * inv_voxel2_ + off2_[2]);
    return v < 0.0f ? 0.0f : (v > 255.0f ? 255.0f : v);
  }

  bool uniform() const { return uniform_; }
  int grid_size() const { return n_; }
  const TextureSpec& spec() const { return spec_; }

 private:
  float Trilinear(double gx, double gy, double gz) const {
    const double fx = std::floor(gx), fy = std::floor(gy), fz = std::floor(gz);
    const float tx = float(gx - fx), ty = float(gy - fy), tz = float(gz - fz);
    // Periodic wrap by masking: N is a power of two and two's complement makes negative
    // coordinates wrap correctly too.
    const int m = n_ - 1;
    const int ix = int(int64_t(fx) & m), iy = int(int64_t(fy) & m), iz = int(int64_t(fz) & m);
    const int jx = (ix + 1) & m, jy = (iy + 1) & m, jz = (iz + 1) & m;
    const float* g = grid_.data();
    auto at = [&](int i, int j) { return g + (size_t(i) * n_ + j) * n_; };
    const float *p00 = at(ix, iy), *p01 = at(ix, jy), *p10 = at(jx, iy), *p11 = at(jx, jy);
    const float a00 = p00[iz] + tz * (p00[jz] - p00[iz]);
    const float a01 = p01[iz] + tz * (p01[jz] - p01[iz]);
    const float a10 = p10[iz] + tz * (p10[jz] - p10[iz]);
    const float a11 = p11[iz] + tz * (p11[jz] - p11[iz]);
    const float b0 = a00 + ty * (a01 - a00), b1 = a10 + ty * (a11 - a10);
    return b0 + tx * (b1 - b0);
  }

  TextureSpec spec_;
  bool uniform_ = false;
  int n_ = 0;
  std::vector<float> grid_;  // N^3 values, last index (z) fastest, already scaled to grey levels
  double inv_voxel1_ = 1.0, inv_voxel2_ = 1.0;
  double c2_ = 1.0, s2_ = 0.0;  // rotation of the second layer about the vertical
  double off1_[3] = {0, 0, 0}, off2_[3] = {0, 0, 0};
};

}  // namespace meander::world
