// Column distances of min-warping for every scale (paper §2, eqs. 1 and 2); see the header for
// the fixed order of float operations that makes all implementations agree to the bit.

#include "meander/homing/scale_plane_stack.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal/simd.hpp"
#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"

namespace meander::homing {
namespace {

constexpr int kMaxHeight = 256;  // bound of the input check (elevations beyond 90° do not exist)

int RoundUp(int n, int m) { return (n + m - 1) / m * m; }

// Rows counted from the horizon: u = 0 is the image's bottom row. Values rounded to 0..255.
std::vector<float> QuantizeFromHorizon(const Panorama& p) {
  std::vector<float> out(size_t(p.width) * p.height);
  for (int u = 0; u < p.height; ++u) {
    const float* src = &p.pixels[size_t(p.height - 1 - u) * p.width];
    float* dst = &out[size_t(u) * p.width];
    for (int c = 0; c < p.width; ++c) dst[c] = std::floor(std::clamp(src[c], 0.0f, 255.0f) + 0.5f);
  }
  return out;
}

// Output row u of a column magnified by m >= 1 about the horizon is (1 − t)·v[i0] + t·v[i1].
struct MagnifyTap {
  int i0 = 0, i1 = 0;
  float t = 0.0f;
};

std::vector<MagnifyTap> MagnifyTaps(int height, double m, const std::string& model) {
  std::vector<MagnifyTap> taps(height);
  for (int u = 0; u < height; ++u) {
    const double e = u + 0.5;  // elevation of the output row centre [deg] (1 row per degree)
    const double src = model == "tangent" ? RadToDeg(std::atan(std::tan(DegToRad(std::min(e, 89.5))) / m)) : e / m;
    const double pos = std::max(src - 0.5, 0.0);
    const int i0 = std::min(static_cast<int>(std::floor(pos)), height - 1);
    const int i1 = std::min(i0 + 1, height - 1);
    taps[u] = {i0, i1, i1 == i0 ? 0.0f : static_cast<float>(pos - i0)};
  }
  return taps;
}

// One side of one scale: `rows` rows from the horizon, `width` columns, and the norms of the
// columns as compared (magnified where the side is the magnified one).
struct Side {
  int rows = 0;
  std::vector<float> v;      // rows x width
  std::vector<float> norms;  // width
};

// Norms of the columns of img (height rows) magnified by the taps, summed in row order.
std::vector<float> MagnifiedNorms(const std::vector<float>& img, int width, const std::vector<MagnifyTap>& taps,
                                  double& max_norm2) {
  std::vector<float> n2(width, 0.0f);
  for (const MagnifyTap& t : taps) {
    const float* r0 = &img[size_t(t.i0) * width];
    const float* r1 = &img[size_t(t.i1) * width];
    const float s0 = 1.0f - t.t;
    for (int c = 0; c < width; ++c) {
      float x = s0 * r0[c];
      x = x + t.t * r1[c];
      n2[c] = n2[c] + x * x;
    }
  }
  std::vector<float> norms(width);
  for (int c = 0; c < width; ++c) {
    max_norm2 = std::max(max_norm2, double(n2[c]));
    norms[c] = std::sqrt(n2[c]);
  }
  return norms;
}

// The dot product of a magnified column M·b with a column a equals (Mᵀ·a)·b, and Mᵀ·a (the
// other column "folded" onto the unmagnified axis) has only about height/m non-zero rows: the
// dot products of scale σ cost min(σ, 1/σ) of a full column, 63% of the work saved over the
// paper's scale set. fold[v] = Σ_u M[u][v]·a[u], accumulated in row order u.
// Rows of a column folded by the taps (the last source row they read, plus one).
int FoldedRows(const std::vector<MagnifyTap>& taps) {
  int rows = 0;
  for (const MagnifyTap& t : taps) rows = std::max(rows, t.i1 + 1);
  return rows;
}

Side Fold(const std::vector<float>& img, int width, const std::vector<MagnifyTap>& taps) {
  Side side;
  side.rows = FoldedRows(taps);
  side.v.assign(size_t(side.rows) * width, 0.0f);
  for (size_t u = 0; u < taps.size(); ++u) {
    const MagnifyTap& t = taps[u];
    const float* src = &img[u * width];
    float* d0 = &side.v[size_t(t.i0) * width];
    float* d1 = &side.v[size_t(t.i1) * width];
    const float s0 = 1.0f - t.t;
    for (int c = 0; c < width; ++c) d0[c] = d0[c] + s0 * src[c];
    for (int c = 0; c < width; ++c) d1[c] = d1[c] + t.t * src[c];
  }
  return side;
}

// The first `rows` rows of img; with norms of the whole columns when asked.
Side Plain(const std::vector<float>& img, int width, int rows, double* max_norm2) {
  Side side{rows, std::vector<float>(img.begin(), img.begin() + size_t(rows) * width), {}};
  if (max_norm2) {
    std::vector<MagnifyTap> identity(img.size() / width);
    for (size_t u = 0; u < identity.size(); ++u) identity[u] = {int(u), int(u), 0.0f};
    side.norms = MagnifiedNorms(img, width, identity, *max_norm2);
  }
  return side;
}

// One image's side of every scale, rows from the horizon. σ > 1: the current column is
// magnified, so side A (the snapshot's) is the snapshot folded by σ and side B the current's
// first rows; σ < 1 the other way round. Both sides of a scale have the same number of rows (the
// folded side's, which the taps alone fix). max_norm2: the largest squared norm of a column as
// this side compares it (whole, or magnified).
struct RoleSides {
  std::vector<Side> scales;
  double max_norm2 = 0.0;
};

RoleSides MakeRoleSides(const Panorama& image, ViewRole role, const MinWarpGeometry& g) {
  const int W = image.width, H = image.height;
  const auto img = QuantizeFromHorizon(image);
  RoleSides out;
  // The whole image with its whole-column norms: the side of σ = 1, and the norms of every
  // folded side (a fold changes the rows compared, not the column's norm).
  const Side whole = Plain(img, W, H, &out.max_norm2);
  for (double sigma : g.scale_set.scales) {
    if (sigma == 1.0) {
      out.scales.push_back(whole);
      continue;
    }
    const bool current_magnified = sigma > 1.0;
    const auto taps = MagnifyTaps(H, current_magnified ? sigma : 1.0 / sigma, g.elevation_model);
    const bool magnified = current_magnified == (role == ViewRole::kCurrent);
    if (magnified) {
      Side kept = Plain(img, W, FoldedRows(taps), nullptr);
      kept.norms = MagnifiedNorms(img, W, taps, out.max_norm2);
      out.scales.push_back(std::move(kept));
    } else {
      Side folded = Fold(img, W, taps);
      folded.norms = whole.norms;
      out.scales.push_back(std::move(folded));
    }
  }
  return out;
}

// Both sides of a pair (the reference build's input).
struct ScaleSides {
  std::vector<Side> a, b;
  double max_norm2 = 0.0;
};

ScaleSides MakeSides(const Panorama& snapshot, const Panorama& current, const MinWarpGeometry& g) {
  RoleSides a = MakeRoleSides(snapshot, ViewRole::kSnapshot, g);
  RoleSides b = MakeRoleSides(current, ViewRole::kCurrent, g);
  return {std::move(a.scales), std::move(b.scales), std::max(a.max_norm2, b.max_norm2)};
}

// Plain scalar loops over (s, i, j) in natural order; the dot product as fused multiply-adds in
// row order, the order every implementation uses.
void BuildReference(const ScaleSides& sides, const MinWarpOptions& options, float units_per_j2, ScalePlaneStack& out) {
  const int W = out.width(), n = out.steps_alpha(), R = out.row_length();
  const float w = static_cast<float>(options.w), w1 = static_cast<float>(1.0 - options.w);
  for (int s = 0; s < out.num_scales(); ++s) {
    const Side& a = sides.a[s];
    const Side& b = sides.b[s];
    for (int i = 0; i < W; ++i) {
      for (int j = 0; j < W; ++j) {
        float g = 0.0f;
        for (int u = 0; u < a.rows; ++u) g = std::fma(a.v[size_t(u) * W + i], b.v[size_t(u) * W + j], g);
        const int d = (j - i + W) % W;
        int16_t* row = out.MutableRow(s, d, i % out.cols_per_alpha());
        const int16_t v = internal::QuantizedJ2(a.norms[i], b.norms[j], g, w, w1, units_per_j2);
        for (int k = i / out.cols_per_alpha(); k < R; k += n) row[k] = v;
      }
    }
  }
}

// The fast build works on columns permuted into the table's order: column i = k·q + r sits at
// [u][r][k]. Side A has KA = RoundUp(n, 8) positions per (u, r) (zero padded), side B KB = 2n + 16
// (cyclic), so that for fixed (r, d) the partners of k = 0, 1, 2 ... are consecutive.
PreparedView::Scale Permute(const Side& side, ViewRole role, int W, int q, int n) {
  const bool cyclic = role == ViewRole::kCurrent;
  const int K = cyclic ? 2 * n + 16 : RoundUp(n, 8);
  PreparedView::Scale p;
  p.rows = side.rows;
  p.values.assign(size_t(side.rows) * q * K, 0.0f);
  p.norms.assign(size_t(q) * K, 0.0f);
  // Cyclic continuation of a B row: positions n .. K-1 repeat 0 .. K-n-1.
  auto extend = [n, K, cyclic](float* row) {
    if (cyclic)
      for (int k = n; k < K; ++k) row[k] = row[k - n];
  };
  for (int r = 0; r < q; ++r) {
    float* pn = &p.norms[size_t(r) * K];
    for (int k = 0, c = r; k < n; ++k, c += q) pn[k] = side.norms[c];
    extend(pn);
  }
  for (int u = 0; u < side.rows; ++u) {
    const float* v = &side.v[size_t(u) * W];
    for (int r = 0; r < q; ++r) {
      float* pv = &p.values[(size_t(u) * q + r) * K];
      for (int k = 0, c = r; k < n; ++k, c += q) pv[k] = v[c];
      extend(pv);
    }
  }
  return p;
}

// One block of the fast build: rows (s, d_t = dr + q·(g0 + t), r) for t < count, positions
// kb .. kb+7. Partner of position k in row d_t is B position k + e0 + g0 + t of residue rr.
struct BlockArgs {
  const PreparedView::Scale* pa;  // side A (snapshot) of the scale
  const PreparedView::Scale* pb;  // side B (current)
  int H, q, KA, KB, r, rr, e0, g0, kb, count;
  float w, w1, units;
};

void BlockPortable(const BlockArgs& x, int16_t* const* rows) {
  float acc[8][8] = {};
  for (int u = 0; u < x.H; ++u) {
    const float* a = &x.pa->values[(size_t(u) * x.q + x.r) * x.KA + x.kb];
    const float* b = &x.pb->values[(size_t(u) * x.q + x.rr) * x.KB + x.kb + x.e0 + x.g0];
    for (int t = 0; t < 8; ++t)
      for (int l = 0; l < 8; ++l) acc[t][l] = std::fma(a[l], b[t + l], acc[t][l]);
  }
  const float* na = &x.pa->norms[size_t(x.r) * x.KA + x.kb];
  const float* nb = &x.pb->norms[size_t(x.rr) * x.KB + x.kb + x.e0 + x.g0];
  for (int t = 0; t < x.count; ++t)
    for (int l = 0; l < 8; ++l) rows[t][x.kb + l] = internal::QuantizedJ2(na[l], nb[t + l], acc[t][l], x.w, x.w1, x.units);
}

#if MEANDER_HOMING_HAVE_AVX2_PATH
MEANDER_TARGET_AVX2 void BlockAvx2(const BlockArgs& x, int16_t* const* rows) {
  __m256 acc0 = _mm256_setzero_ps(), acc1 = acc0, acc2 = acc0, acc3 = acc0, acc4 = acc0, acc5 = acc0, acc6 = acc0,
         acc7 = acc0;
  const float* a = &x.pa->values[size_t(x.r) * x.KA + x.kb];
  const float* b = &x.pb->values[size_t(x.rr) * x.KB + x.kb + x.e0 + x.g0];
  const size_t sa = size_t(x.q) * x.KA, sb = size_t(x.q) * x.KB;
  // Fused multiply-adds in row order, as in the scalar loops: the same bits.
  for (int u = 0; u < x.H; ++u, a += sa, b += sb) {
    const __m256 va = _mm256_loadu_ps(a);
    acc0 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 0), acc0);
    acc1 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 1), acc1);
    acc2 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 2), acc2);
    acc3 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 3), acc3);
    acc4 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 4), acc4);
    acc5 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 5), acc5);
    acc6 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 6), acc6);
    acc7 = _mm256_fmadd_ps(va, _mm256_loadu_ps(b + 7), acc7);
  }
  const __m256 acc[8] = {acc0, acc1, acc2, acc3, acc4, acc5, acc6, acc7};
  const __m256 na = _mm256_loadu_ps(&x.pa->norms[size_t(x.r) * x.KA + x.kb]);
  const float* nb = &x.pb->norms[size_t(x.rr) * x.KB + x.kb + x.e0 + x.g0];
  const __m256 w = _mm256_set1_ps(x.w), w1 = _mm256_set1_ps(x.w1), units = _mm256_set1_ps(x.units);
  const __m256 zero = _mm256_setzero_ps(), cap = _mm256_set1_ps(32767.0f), half = _mm256_set1_ps(0.5f);
  for (int t = 0; t < x.count; ++t) {
    // The same operations in the same order as internal::QuantizedJ2.
    const __m256 vnb = _mm256_loadu_ps(nb + t);
    __m256 t1 = _mm256_sub_ps(na, vnb);
    t1 = _mm256_mul_ps(t1, t1);
    t1 = _mm256_mul_ps(t1, w);
    __m256 t2 = _mm256_mul_ps(na, vnb);
    t2 = _mm256_sub_ps(t2, acc[t]);
    t2 = _mm256_mul_ps(t2, w1);
    __m256 j2 = _mm256_add_ps(t1, t2);
    j2 = _mm256_max_ps(j2, zero);
    __m256 qv = _mm256_mul_ps(j2, units);
    qv = _mm256_min_ps(qv, cap);
    const __m256i iv = _mm256_cvttps_epi32(_mm256_add_ps(qv, half));
    const __m128i packed = _mm_packs_epi32(_mm256_castsi256_si128(iv), _mm256_extracti128_si256(iv, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(rows[t] + x.kb), packed);
  }
}
#endif

void BuildFast(const PreparedView& a, const PreparedView& b, const MinWarpOptions& options, float units_per_j2,
               bool avx2, ScalePlaneStack& out) {
  const int q = out.cols_per_alpha(), n = out.steps_alpha(), R = out.row_length();
  const int KA = RoundUp(n, 8), KB = 2 * n + 16;
  for (int s = 0; s < out.num_scales(); ++s) {
    BlockArgs x{&a.scales[s], &b.scales[s], a.scales[s].rows, q, KA, KB, 0, 0, 0, 0, 0, 0,
                static_cast<float>(options.w), static_cast<float>(1.0 - options.w), units_per_j2};
    for (int r = 0; r < q; ++r) {
      for (int dr = 0; dr < q; ++dr) {
        x.r = r;
        x.rr = (r + dr) % q;
        x.e0 = (r + dr) / q;
        for (x.g0 = 0; x.g0 < n; x.g0 += 8) {
          x.count = std::min(8, n - x.g0);
          int16_t* rows[8];
          for (int t = 0; t < x.count; ++t) rows[t] = out.MutableRow(s, dr + q * (x.g0 + t), r);
          for (x.kb = 0; x.kb < n; x.kb += 8) {
#if MEANDER_HOMING_HAVE_AVX2_PATH
            if (avx2) {
              BlockAvx2(x, rows);
              continue;
            }
#endif
            BlockPortable(x, rows);
          }
          // Cyclic continuation of each row (the search reads runs that wrap around).
          for (int t = 0; t < x.count; ++t) {
            int16_t* row = rows[t];
            int k = n;
            for (; k + n <= R; k += n) std::memcpy(row + k, row, sizeof(int16_t) * n);
            for (; k < R; ++k) row[k] = row[k - n];
          }
        }
      }
    }
  }
  (void)avx2;
}

}  // namespace

int SelectScale(const ScaleSet& set, double x, double y) {
  const double num = std::sin(x), den = std::sin(x + y);
  double sigma;
  if (std::abs(num) < 1e-12 && std::abs(den) < 1e-12) {
    sigma = 1.0;  // on the movement axis: 0/0, the column keeps its size
  } else if (std::abs(den) < 1e-12) {
    return -1;  // σ → ∞
  } else {
    sigma = num / den;
  }
  const auto& t = set.thresholds;
  if (!(sigma >= t.front()) || !(sigma < t.back())) return -1;
  const auto it = std::upper_bound(t.begin(), t.end(), sigma);
  return static_cast<int>(it - t.begin()) - 1;
}

std::shared_ptr<const MinWarpGeometry> BuildMinWarpGeometry(int width, const MinWarpOptions& options) {
  if (width <= 0) throw InputError("minwarp", "image width", "must be positive");
  if (width % options.steps_alpha != 0)
    throw InputError("minwarp", "steps_alpha",
                     std::to_string(options.steps_alpha) + " does not divide the image width " + std::to_string(width));
  if (width % options.steps_psi != 0)
    throw InputError("minwarp", "steps_psi",
                     std::to_string(options.steps_psi) + " does not divide the image width " + std::to_string(width));
  auto g = std::make_shared<MinWarpGeometry>();
  g->width = width;
  g->steps_alpha = options.steps_alpha;
  g->steps_psi = options.steps_psi;
  g->cols_per_alpha = width / options.steps_alpha;
  g->cols_per_psi = width / options.steps_psi;
  g->scale_set = ParseScaleSet(options);
  g->elevation_model = options.elevation_model;
  const double step = kTwoPi / width;
  const int half = width / 2;
  for (int xo = 0; xo < width; ++xo) {
    g->run_begin.push_back(static_cast<int>(g->runs.size()));
    // x in columns, wrapped to [-W/2, W/2); x = 0 takes the branch y >= 0 (§2's two intervals).
    const int xc = xo < (width + 1) / 2 ? xo : xo - width;
    int y_first, y_last;
    if (xc >= 0) {
      y_first = 0;
      y_last = half - xc;
    } else {
      y_first = -half - xc;
      y_last = 0;
    }
    for (int y = y_first; y <= y_last; ++y) {
      const int s = SelectScale(g->scale_set, xc * step, y * step);
      if (s < 0) continue;
      ++g->candidates_per_hypothesis;
      if (!g->runs.empty() && static_cast<int>(g->runs.size()) > g->run_begin.back() && g->runs.back().scale == s &&
          g->runs.back().y_last == y - 1) {
        g->runs.back().y_last = y;
      } else {
        g->runs.push_back({y, y, s});
      }
    }
  }
  g->run_begin.push_back(static_cast<int>(g->runs.size()));
  return g;
}

void ScalePlaneStack::Reset(int width, int height, std::shared_ptr<const MinWarpGeometry> geometry,
                            double j2_per_unit) {
  width_ = width;
  height_ = height;
  geometry_ = std::move(geometry);
  num_scales_ = static_cast<int>(geometry_->scale_set.scales.size());
  q_ = geometry_->cols_per_alpha;
  steps_alpha_ = geometry_->steps_alpha;
  row_length_ = 2 * steps_alpha_ + 16;
  j2_per_unit_ = j2_per_unit;
  const size_t need = size_t(num_scales_) * width_ * q_ * row_length_;
  if (need > capacity_) {
    data_ = std::make_unique_for_overwrite<int16_t[]>(need);
    capacity_ = need;
  }
}

void CheckMinWarpInput(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                       const std::string& source) {
  if (snapshot.empty() || current.empty()) throw InputError(source, "image", "an image is empty (no pixels)");
  if (snapshot.width != current.width || snapshot.height != current.height)
    throw InputError(source, "image size",
                     "the images differ in size: " + std::to_string(snapshot.width) + "x" +
                         std::to_string(snapshot.height) + " vs " + std::to_string(current.width) + "x" +
                         std::to_string(current.height) + " (they must be equal)");
  if (snapshot.pixels.size() != size_t(snapshot.width) * snapshot.height ||
      current.pixels.size() != size_t(current.width) * current.height)
    throw InputError(source, "image", "pixel count does not match width x height");
  if (snapshot.height > kMaxHeight)
    throw InputError(source, "image height", std::to_string(snapshot.height) + " rows; allowed 1 .. 256");
  if (snapshot.width % options.steps_alpha != 0)
    throw InputError(source, "image width",
                     std::to_string(snapshot.width) + " is not divisible by minwarp.steps_alpha = " +
                         std::to_string(options.steps_alpha));
  if (snapshot.width % options.steps_psi != 0)
    throw InputError(source, "image width",
                     std::to_string(snapshot.width) + " is not divisible by minwarp.steps_psi = " +
                         std::to_string(options.steps_psi));
}

namespace {

std::shared_ptr<const MinWarpGeometry> MatchingGeometry(int width, const MinWarpOptions& options,
                                                        std::shared_ptr<const MinWarpGeometry> geometry) {
  if (!geometry || geometry->width != width || geometry->steps_alpha != options.steps_alpha ||
      geometry->steps_psi != options.steps_psi || geometry->elevation_model != options.elevation_model)
    geometry = BuildMinWarpGeometry(width, options);
  return geometry;
}

// J² never exceeds the larger squared column norm (eq. 2 with non-negative pixels), so this
// unit never saturates; an all-black pair gives an all-zero table.
float UnitsPerJ2(double max_norm2) { return max_norm2 > 0 ? 32767.0f / static_cast<float>(max_norm2) : 0.0f; }
double J2PerUnit(float units_per_j2) { return units_per_j2 > 0 ? double(1.0f / units_per_j2) : 0.0; }

}  // namespace

std::shared_ptr<const PreparedView> PrepareView(const Panorama& image, ViewRole role, const MinWarpOptions& options,
                                                std::shared_ptr<const MinWarpGeometry> geometry) {
  CheckMinWarpInput(image, image, options, "min-warping input");
  auto view = std::make_shared<PreparedView>();
  view->role = role;
  view->width = image.width;
  view->height = image.height;
  view->geometry = MatchingGeometry(image.width, options, std::move(geometry));
  const RoleSides sides = MakeRoleSides(image, role, *view->geometry);
  view->max_norm2 = sides.max_norm2;
  for (const Side& side : sides.scales)
    view->scales.push_back(Permute(side, role, image.width, view->geometry->cols_per_alpha, options.steps_alpha));
  return view;
}

void BuildScalePlanesInto(const PreparedView& snapshot, const PreparedView& current, const MinWarpOptions& options,
                          ScalePlaneStack& out) {
  if (snapshot.role != ViewRole::kSnapshot || current.role != ViewRole::kCurrent)
    throw InputError("min-warping input", "prepared views", "the first must be prepared as the snapshot, the second as the current view");
  if (snapshot.width != current.width || snapshot.height != current.height || snapshot.geometry != current.geometry ||
      options.implementation == "reference")
    throw InputError("min-warping input", "prepared views",
                     "the two views must be of one size, prepared with one geometry, for the fast or portable build");
  const float units_per_j2 = UnitsPerJ2(std::max(snapshot.max_norm2, current.max_norm2));
  out.Reset(snapshot.width, snapshot.height, snapshot.geometry, J2PerUnit(units_per_j2));
  BuildFast(snapshot, current, options, units_per_j2, options.implementation == "fast" && internal::CpuHasAvx2(), out);
}

void BuildScalePlanesInto(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                          std::shared_ptr<const MinWarpGeometry> geometry, ScalePlaneStack& out) {
  CheckMinWarpInput(snapshot, current, options, "min-warping input");
  geometry = MatchingGeometry(snapshot.width, options, std::move(geometry));
  if (options.implementation == "reference") {
    const ScaleSides sides = MakeSides(snapshot, current, *geometry);
    const float units_per_j2 = UnitsPerJ2(sides.max_norm2);
    out.Reset(snapshot.width, snapshot.height, geometry, J2PerUnit(units_per_j2));
    BuildReference(sides, options, units_per_j2, out);
    return;
  }
  BuildScalePlanesInto(*PrepareView(snapshot, ViewRole::kSnapshot, options, geometry),
                       *PrepareView(current, ViewRole::kCurrent, options, geometry), options, out);
}

ScalePlaneStack BuildScalePlanes(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                                 std::shared_ptr<const MinWarpGeometry> geometry) {
  ScalePlaneStack stack;
  BuildScalePlanesInto(snapshot, current, options, std::move(geometry), stack);
  return stack;
}

}  // namespace meander::homing
