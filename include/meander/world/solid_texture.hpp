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

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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
  float Sample(double x, double y, double z) const { return SampleLine(LineAt(x, y), z); }

  // The texture along the vertical line through (x, y): the horizontal half of the trilinear
  // interpolation done once, so that many heights on one wall face (a panorama column) cost a
  // 1-D interpolation each. Sample(x, y, z) == SampleLine(LineAt(x, y), z) exactly.
  struct VerticalLine {
    const float* column[2][4] = {};  // per layer: the 4 grid columns around (x, y)
    float weight[2][4] = {};         // their bilinear weights
  };
  VerticalLine LineAt(double x, double y) const {
    VerticalLine line;
    if (uniform_) return line;
    const double x2 = c2_ * x - s2_ * y, y2 = s2_ * x + c2_ * y;
    Horizontal(x * inv_voxel1_ + off1_[0], y * inv_voxel1_ + off1_[1], line.column[0], line.weight[0]);
    Horizontal(x2 * inv_voxel2_ + off2_[0], y2 * inv_voxel2_ + off2_[1], line.column[1], line.weight[1]);
    return line;
  }
  float SampleLine(const VerticalLine& line, double z) const {
    if (uniform_) return kUniformGrey;
    LineCursor cursor(*this, line);
    return cursor.At(z);
  }

  // Many heights on one vertical line, cheaply when they come in ascending order: the bilinear
  // values of the two grid planes around the last height are kept, so a run of heights within
  // one voxel costs one lerp per layer. Gives exactly SampleLine's values in any order.
  class LineCursor {
   public:
    // Copies what it needs (no references back into the texture or the line), so that the
    // compiler can keep it in registers while the caller stores samples.
    LineCursor(const SolidTexture& texture, const VerticalLine& line) : uniform_(texture.uniform_), mask_(texture.n_ - 1) {
      for (int k = 0; k < 2; ++k) {
        layer_[k].scale = k == 0 ? texture.inv_voxel1_ : texture.inv_voxel2_;
        layer_[k].offset = (k == 0 ? texture.off1_[2] : texture.off2_[2]) + kShift;
        for (int c = 0; c < 4; ++c) {
          layer_[k].column[c] = line.column[k][c];
          layer_[k].weight[c] = line.weight[k][c];
        }
      }
    }
    float At(double z) { return std::clamp(AtUnclamped(z), 0.0f, 255.0f); }
    // Without the clamp to [0, 255], for callers that average many samples and clamp once (the
    // clamp's compare-and-branch is a noticeable share of a panorama's cost).
    float AtUnclamped(double z) {
      if (uniform_) return kUniformGrey;
      return kMeanGrey + layer_[0].At(z, mask_) + layer_[1].At(z, mask_);
    }

   private:
    struct Layer {
      double scale = 1.0, offset = 0.0;
      const float* column[4] = {};
      float weight[4] = {};
      int64_t plane = std::numeric_limits<int64_t>::min();
      float below = 0.0f, above = 0.0f;
      float At(double z, int mask) {
        const double gz = z * scale + offset;
        const int64_t fz = static_cast<int64_t>(gz);
        if (fz != plane) {
          const int iz = int(fz & mask), jz = (iz + 1) & mask;
          below = weight[0] * column[0][iz] + weight[1] * column[1][iz] + weight[2] * column[2][iz] + weight[3] * column[3][iz];
          above = weight[0] * column[0][jz] + weight[1] * column[1][jz] + weight[2] * column[2][jz] + weight[3] * column[3][jz];
          plane = fz;
        }
        return below + float(gz - double(fz)) * (above - below);
      }
    };
    bool uniform_;
    int mask_;
    Layer layer_[2];
  };

  bool uniform() const { return uniform_; }
  int grid_size() const { return n_; }
  const TextureSpec& spec() const { return spec_; }

 private:
  // Grid coordinates are shifted by kShift (a multiple of every allowed N) so that they are
  // positive for any point within kilometres of the origin, and truncation equals floor —
  // much cheaper than std::floor on baseline x86-64.
  static constexpr double kShift = 65536.0;
  void Horizontal(double gx, double gy, const float* column[4], float weight[4]) const {
    gx += kShift;
    gy += kShift;
    const int64_t fx = static_cast<int64_t>(gx), fy = static_cast<int64_t>(gy);
    const float tx = float(gx - double(fx)), ty = float(gy - double(fy));
    // Periodic wrap by masking: N is a power of two.
    const int m = n_ - 1;
    const int ix = int(fx & m), iy = int(fy & m), jx = (ix + 1) & m, jy = (iy + 1) & m;
    const float* g = grid_.data();
    column[0] = g + (size_t(ix) * n_ + iy) * n_;
    column[1] = g + (size_t(ix) * n_ + jy) * n_;
    column[2] = g + (size_t(jx) * n_ + iy) * n_;
    column[3] = g + (size_t(jx) * n_ + jy) * n_;
    weight[0] = (1.0f - tx) * (1.0f - ty);
    weight[1] = (1.0f - tx) * ty;
    weight[2] = tx * (1.0f - ty);
    weight[3] = tx * ty;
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
