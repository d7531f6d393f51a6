#pragma once
// The precomputed column distances of min-warping (paper §2, eqs. 1 and 2): for every scale
// factor σ_s of the scale set and every pair (snapshot column i, current column j) the distance
// J²(w) between the two columns after vertical magnification about the horizon row.
//
// Magnification only ever enlarges (the scale set is inversion-symmetric, §2): for σ ≥ 1 the
// current column is magnified by σ (a landmark farther from the current position appears lower
// there), for σ < 1 the snapshot column by 1/σ. Row u counted from the horizon (u = 0 is the
// bottom row, elevation [0°, 1°)) of the magnified column takes the source at elevation
// (u + 0.5)/m ("linear", the paper) or atan(tan((u + 0.5)°)/m) ("tangent"), m the magnification,
// linearly interpolated, clamped at the bottom row.
//
// The dot product of a magnified column M·b with a column a is computed as (Mᵀ·a)·b: the other
// column folded onto the unmagnified axis has only about H/m non-zero rows, so scale σ costs
// min(σ, 1/σ) of a full column (5.65 instead of 9 column lengths for the paper's set).
//
// One fixed order of float operations, so that every implementation produces the same bytes:
// pixels rounded to 0..255, the folding and the norms computed by shared code, each dot product
// as fused multiply-adds in row order (std::fma in the scalar code, vfmadd in the AVX2 code),
// J² by one fixed sequence without contraction (the module builds with -ffp-contract=off), and
// stored as int16 in 0..32767 units of max‖column‖² / 32767 (J² never exceeds the larger
// squared column norm, so nothing saturates).
//
// Layout (chosen for the vectorised search): value (s, i, j) is stored at row (s, d, r) and
// position k, where d = (j − i) mod W, i = k·q + r, q = W / steps_alpha; each row holds its
// steps_alpha values followed by a cyclic copy so that any run of steps_alpha consecutive
// positions starting below steps_alpha is contiguous.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "meander/core/panorama.hpp"
#include "meander/homing/min_warp_options.hpp"

namespace meander::homing {

// Everything of the search that depends only on the image width and the options: for each
// snapshot-column offset x (in columns, 0..W-1, angle wrap(x·2π/W) from α) the runs of
// current-column offsets y (signed columns, §2: x ∈ [0, π] → y ∈ [0, π − x], x ∈ [−π, 0) →
// y ∈ [−π − x, 0]) that use the same scale index, σ = sin x / sin(x + y) (eq. 1). On the
// movement axis (0/0) σ = 1.
struct MinWarpGeometry {
  struct Run {
    int y_first = 0;  // first y [columns], inclusive
    int y_last = 0;   // last y [columns], inclusive
    int scale = 0;    // index into the scale set
  };
  int width = 0;
  int steps_alpha = 0, steps_psi = 0;
  int cols_per_alpha = 0, cols_per_psi = 0;  // W / steps
  ScaleSet scale_set;
  std::string elevation_model;
  std::vector<int> run_begin;  // width + 1 entries: runs of x are runs[run_begin[x] .. run_begin[x+1])
  std::vector<Run> runs;
  int64_t candidates_per_hypothesis = 0;  // (x, y) pairs compared for one (α, ψ)
};

// Builds the geometry for images `width` columns wide. Throws InputError when a step count does
// not divide the width or the scale set is malformed.
std::shared_ptr<const MinWarpGeometry> BuildMinWarpGeometry(int width, const MinWarpOptions& options);

// The scale index for angles x, y [rad] (eq. 1 and the thresholds), or -1 outside the thresholds.
int SelectScale(const ScaleSet& set, double x, double y);

class ScalePlaneStack {
 public:
  int width() const { return width_; }
  int height() const { return height_; }
  int num_scales() const { return num_scales_; }
  int cols_per_alpha() const { return q_; }
  int steps_alpha() const { return steps_alpha_; }
  int row_length() const { return row_length_; }
  // J² units of one table step: J² = value · j2_per_unit.
  double j2_per_unit() const { return j2_per_unit_; }
  const MinWarpGeometry& geometry() const { return *geometry_; }
  const std::shared_ptr<const MinWarpGeometry>& geometry_ptr() const { return geometry_; }

  // Quantised J² between snapshot column i and current column j at scale s.
  int16_t at(int s, int i, int j) const {
    const int d = (j - i + width_) % width_;
    return Row(s, d, i % q_)[i / q_];
  }
  // The row of (s, d, r): row_length() values, position k for snapshot column i = k·q + r.
  const int16_t* Row(int s, int d, int r) const {
    return data_.get() + ((size_t(s) * width_ + d) * q_ + r) * row_length_;
  }
  int16_t* MutableRow(int s, int d, int r) {
    return data_.get() + ((size_t(s) * width_ + d) * q_ + r) * row_length_;
  }
  size_t bytes() const { return capacity_ * sizeof(int16_t); }

  // Sets the shape; reuses the memory when it is large enough (contents undefined after).
  void Reset(int width, int height, std::shared_ptr<const MinWarpGeometry> geometry, double j2_per_unit);

 private:
  int width_ = 0, height_ = 0, num_scales_ = 0, q_ = 1, steps_alpha_ = 0, row_length_ = 0;
  double j2_per_unit_ = 1.0;
  std::shared_ptr<const MinWarpGeometry> geometry_;
  std::unique_ptr<int16_t[]> data_;
  size_t capacity_ = 0;
};

// Throws InputError(source, field, problem) unless both images are non-empty, of one size, at
// most 256 rows high and their width is divisible by both step counts.
void CheckMinWarpInput(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                       const std::string& source);

// Which image of a pair a prepared view is: the snapshot (side A of the tables) or the current
// view (side B).
enum class ViewRole { kSnapshot, kCurrent };

// One image's half of the tables: quantised, folded or cut for every scale, norms, permuted into
// the fast build's layout. A pair's table depends on its two images only through these halves,
// so an image prepared once can be paired many times, leaving each pair only its dot products:
// a map node's view is a landmark for several places on the next lane, and the current view is
// compared with every landmark of a correction step. Immutable once made.
struct PreparedView {
  struct Scale {
    int rows = 0;               // rows compared at this scale
    std::vector<float> values;  // rows x q x K, K = RoundUp(n, 8) (snapshot) or 2n + 16 (current, cyclic)
    std::vector<float> norms;   // q x K
  };
  ViewRole role = ViewRole::kSnapshot;
  int width = 0, height = 0;
  std::shared_ptr<const MinWarpGeometry> geometry;
  std::vector<Scale> scales;
  double max_norm2 = 0.0;  // largest squared column norm as compared (sets the table's unit)
};

// Prepares one image for its role. `geometry` may be passed to reuse it (it is rebuilt when it
// does not match). Throws InputError on bad input (CheckMinWarpInput with the image paired with
// itself).
std::shared_ptr<const PreparedView> PrepareView(const Panorama& image, ViewRole role, const MinWarpOptions& options,
                                                std::shared_ptr<const MinWarpGeometry> geometry = nullptr);
// The column distances of a prepared pair, the same table as from the two images (fast and
// portable builds; options.implementation "reference" works on images only and throws here).
// Throws InputError when the roles, sizes or geometries do not match.
void BuildScalePlanesInto(const PreparedView& snapshot, const PreparedView& current, const MinWarpOptions& options,
                          ScalePlaneStack& out);

// The column distances for every scale (see above). `geometry` may be passed to reuse it (it
// must match the width and options); otherwise it is built. options.implementation selects the
// code; all give identical tables. Throws InputError on bad input (CheckMinWarpInput).
ScalePlaneStack BuildScalePlanes(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                                 std::shared_ptr<const MinWarpGeometry> geometry = nullptr);
// The same into an existing stack, reusing its memory (the particle filter calls this often).
void BuildScalePlanesInto(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                          std::shared_ptr<const MinWarpGeometry> geometry, ScalePlaneStack& out);

}  // namespace meander::homing
