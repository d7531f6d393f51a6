// The min-warping search (paper §2). Three implementations of one definition:
//  - reference: for every hypothesis (α, ψ), for every snapshot column, the minimum over the
//    candidates y read one by one through ScalePlaneStack::at;
//  - portable and AVX2: the same sums, vectorised over consecutive α steps. For snapshot offset
//    x = m·q + r from α and current offset y, the value of hypothesis (k, p) is at row
//    (s(x, y), d = y − ψ_p, r), position (k + m) mod n, so all α of the window are one contiguous
//    run of int16 in a table row; the min over y is a running element-wise minimum, the sum over
//    x an int32 accumulation. Integer arithmetic: every path gives the same sums and the same
//    first minimum.

#include "meander/homing/min_warp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "internal/simd.hpp"
#include "meander/core/angles.hpp"

namespace meander::homing {
namespace {

constexpr int16_t kNoCandidate = 32767;

// v in [-2W, 2W) wrapped to [0, W) without a division (this runs once per run of candidates).
inline int WrapColumn(int v, int W) {
  v += 2 * W;
  while (v >= W) v -= W;
  return v;
}

// Sums of the column minima, psi-major: sums[pi * alpha_count + ai] for the window's ψ index pi
// and α index ai.
using Sums = std::vector<int64_t>;

Sums SearchReference(const ScalePlaneStack& st, const SearchWindow& win) {
  const MinWarpGeometry& g = st.geometry();
  const int W = st.width();
  Sums sums(size_t(win.psi_count) * win.alpha_count, 0);
  for (int pi = 0; pi < win.psi_count; ++pi) {
    const int psi_col = ((win.psi_first + pi) % g.steps_psi) * g.cols_per_psi;
    for (int ai = 0; ai < win.alpha_count; ++ai) {
      const int alpha_col = ((win.alpha_first + ai) % g.steps_alpha) * g.cols_per_alpha;
      int64_t sum = 0;
      for (int x = 0; x < W; ++x) {
        const int i = (alpha_col + x) % W;
        int16_t best = kNoCandidate;
        for (int ri = g.run_begin[x]; ri < g.run_begin[x + 1]; ++ri) {
          const auto& run = g.runs[ri];
          for (int y = run.y_first; y <= run.y_last; ++y) {
            const int j = ((i - psi_col + y) % W + 2 * W) % W;
            best = std::min(best, st.at(run.scale, i, j));
          }
        }
        sum += best;
      }
      sums[size_t(pi) * win.alpha_count + ai] = sum;
    }
  }
  return sums;
}

void SearchPortable(const ScalePlaneStack& st, const SearchWindow& win, Sums& sums) {
  const MinWarpGeometry& g = st.geometry();
  const int W = st.width(), q = g.cols_per_alpha, n = g.steps_alpha;
  const int L = win.alpha_count;
  std::vector<int16_t> minv(L);
  std::vector<int32_t> acc(size_t(win.psi_count) * L, 0);
  // x in the order r-major (x = m·q + r): consecutive x then read the same table rows shifted
  // by one position, which keeps the rows in cache (the table is several MB).
  for (int xi = 0; xi < W; ++xi) {
    const int r = xi / n, m = xi % n, x = m * q + r;
    const int kstart = (win.alpha_first + m) % n;
    for (int pi = 0; pi < win.psi_count; ++pi) {
      const int psi_col = ((win.psi_first + pi) % g.steps_psi) * g.cols_per_psi;
      std::fill(minv.begin(), minv.end(), kNoCandidate);
      for (int ri = g.run_begin[x]; ri < g.run_begin[x + 1]; ++ri) {
        const auto& run = g.runs[ri];
        int d = WrapColumn(run.y_first - psi_col, W);
        for (int y = run.y_first; y <= run.y_last; ++y) {
          const int16_t* row = st.Row(run.scale, d, r) + kstart;
          for (int l = 0; l < L; ++l) minv[l] = std::min(minv[l], row[l]);
          if (++d == W) d = 0;
        }
      }
      int32_t* a = &acc[size_t(pi) * L];
      for (int l = 0; l < L; ++l) a[l] += minv[l];
    }
  }
  for (size_t k = 0; k < sums.size(); ++k) sums[k] = acc[k];
}

#if MEANDER_HOMING_HAVE_AVX2_PATH
// NB blocks of 16 α steps held in registers while y runs; window lanes beyond alpha_count read
// valid table memory (rows are 2n + 16 long) and are dropped.
template <int NB>
MEANDER_TARGET_AVX2 void SearchAvx2Blocks(const ScalePlaneStack& st, const SearchWindow& win, Sums& sums) {
  const MinWarpGeometry& g = st.geometry();
  const int W = st.width(), q = g.cols_per_alpha, n = g.steps_alpha;
  const int L = win.alpha_count;
  const int lanes = NB * 16;
  std::vector<int32_t> acc(size_t(win.psi_count) * lanes, 0);
  // Distance in int16 between the rows of d and d + 1 (same s, r).
  const ptrdiff_t dstride = ptrdiff_t(q) * st.row_length();
  // x in the order r-major (x = m·q + r): consecutive x then read the same table rows shifted
  // by one position, which keeps the rows in cache (the table is several MB).
  for (int xi = 0; xi < W; ++xi) {
    const int r = xi / n, m = xi % n, x = m * q + r;
    const int kstart = (win.alpha_first + m) % n;
    const int rb = g.run_begin[x], re = g.run_begin[x + 1];
    for (int pi = 0; pi < win.psi_count; ++pi) {
      const int psi_col = ((win.psi_first + pi) % g.steps_psi) * g.cols_per_psi;
      __m256i mv[NB];
      for (int b = 0; b < NB; ++b) mv[b] = _mm256_set1_epi16(kNoCandidate);
      for (int ri = rb; ri < re; ++ri) {
        const auto& run = g.runs[ri];
        int d = WrapColumn(run.y_first - psi_col, W);
        const int16_t* base = st.Row(run.scale, 0, r) + kstart;
        const int16_t* row = base + d * dstride;
        const int16_t* wrap = base + ptrdiff_t(W) * dstride;
        for (int y = run.y_first; y <= run.y_last; ++y) {
          for (int b = 0; b < NB; ++b)
            mv[b] = _mm256_min_epi16(mv[b], _mm256_loadu_si256(reinterpret_cast<const __m256i*>(row + 16 * b)));
          row += dstride;
          if (row == wrap) row = base;
        }
      }
      int32_t* a = &acc[size_t(pi) * lanes];
      for (int b = 0; b < NB; ++b) {
        __m256i lo = _mm256_cvtepi16_epi32(_mm256_castsi256_si128(mv[b]));
        __m256i hi = _mm256_cvtepi16_epi32(_mm256_extracti128_si256(mv[b], 1));
        __m256i* p = reinterpret_cast<__m256i*>(a + 16 * b);
        _mm256_storeu_si256(p, _mm256_add_epi32(_mm256_loadu_si256(p), lo));
        _mm256_storeu_si256(p + 1, _mm256_add_epi32(_mm256_loadu_si256(p + 1), hi));
      }
    }
  }
  for (int pi = 0; pi < win.psi_count; ++pi)
    for (int l = 0; l < L; ++l) sums[size_t(pi) * L + l] = acc[size_t(pi) * lanes + l];
}

bool SearchAvx2(const ScalePlaneStack& st, const SearchWindow& win, Sums& sums) {
  switch ((win.alpha_count + 15) / 16) {
    case 1: SearchAvx2Blocks<1>(st, win, sums); return true;
    case 2: SearchAvx2Blocks<2>(st, win, sums); return true;
    case 3: SearchAvx2Blocks<3>(st, win, sums); return true;
    case 4: SearchAvx2Blocks<4>(st, win, sums); return true;
    case 5: SearchAvx2Blocks<5>(st, win, sums); return true;
    case 6: SearchAvx2Blocks<6>(st, win, sums); return true;
    case 7: SearchAvx2Blocks<7>(st, win, sums); return true;
    case 8: SearchAvx2Blocks<8>(st, win, sums); return true;
    default: return false;  // more than 128 α steps in the window: portable loops
  }
}
#endif

// Parabola vertex offset in [-0.5, 0.5] through (−1, a), (0, b), (1, c), b the minimum.
double ParabolaOffset(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  if (!(den > 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

}  // namespace

SearchWindow FullSearchWindow(const MinWarpOptions& options) {
  return {0, options.steps_alpha, 0, options.steps_psi};
}

SearchWindow MakeSearchWindow(const MinWarpOptions& options, const std::optional<HomingPrediction>& prediction) {
  if (options.search != "predicted" || !prediction) return FullSearchWindow(options);
  const double psi = -prediction->compass;
  const double alpha = prediction->home_angle + psi - kPi;  // β = α − ψ + π
  auto range = [&](double centre, int steps, int& first, int& count) {
    const double step = kTwoPi / steps;
    const int half = static_cast<int>(std::floor(options.window_half_width / step + 1e-9));
    if (2 * half + 1 >= steps) {
      first = 0;
      count = steps;
      return;
    }
    const int c = static_cast<int>(std::lround(WrapAngle2Pi(centre) / step)) % steps;
    first = ((c - half) % steps + steps) % steps;
    count = 2 * half + 1;
  };
  SearchWindow w;
  range(alpha, options.steps_alpha, w.alpha_first, w.alpha_count);
  range(psi, options.steps_psi, w.psi_first, w.psi_count);
  return w;
}

MinWarpResult MinWarp(const ScalePlaneStack& stack, const MinWarpOptions& options, const SearchWindow& window) {
  const MinWarpGeometry& g = stack.geometry();
  SearchWindow win = window;
  win.alpha_count = std::clamp(win.alpha_count, 1, g.steps_alpha);
  win.psi_count = std::clamp(win.psi_count, 1, g.steps_psi);
  win.alpha_first = ((win.alpha_first % g.steps_alpha) + g.steps_alpha) % g.steps_alpha;
  win.psi_first = ((win.psi_first % g.steps_psi) + g.steps_psi) % g.steps_psi;

  Sums sums(size_t(win.psi_count) * win.alpha_count, 0);
  if (options.implementation == "reference") {
    sums = SearchReference(stack, win);
  } else {
    bool done = false;
#if MEANDER_HOMING_HAVE_AVX2_PATH
    if (options.implementation == "fast" && internal::CpuHasAvx2()) done = SearchAvx2(stack, win, sums);
#endif
    if (!done) SearchPortable(stack, win, sums);
  }

  MinWarpResult res;
  res.steps_alpha = g.steps_alpha;
  res.steps_psi = g.steps_psi;
  res.table.assign(size_t(g.steps_alpha) * g.steps_psi, std::numeric_limits<double>::quiet_NaN());
  int64_t best = std::numeric_limits<int64_t>::max();
  int best_pi = 0, best_ai = 0;
  double total = 0.0;
  for (int pi = 0; pi < win.psi_count; ++pi) {
    for (int ai = 0; ai < win.alpha_count; ++ai) {
      const int64_t v = sums[size_t(pi) * win.alpha_count + ai];
      total += double(v);
      const int p = (win.psi_first + pi) % g.steps_psi, k = (win.alpha_first + ai) % g.steps_alpha;
      res.table[size_t(p) * g.steps_alpha + k] = v * stack.j2_per_unit();
      if (v < best) {
        best = v;
        best_pi = pi;
        best_ai = ai;
      }
    }
  }
  res.psi_index = (win.psi_first + best_pi) % g.steps_psi;
  res.alpha_index = (win.alpha_first + best_ai) % g.steps_alpha;
  res.best_sum = best;
  res.match_value = best * stack.j2_per_unit();
  const double mean = total / double(size_t(win.psi_count) * win.alpha_count);
  res.match_ratio = mean > 0.0 ? double(best) / mean : 1.0;
  double da = 0.0, dp = 0.0;
  if (options.subpixel) {
    auto at = [&](int pi, int ai) { return double(sums[size_t(pi) * win.alpha_count + ai]); };
    const bool full_a = win.alpha_count == g.steps_alpha, full_p = win.psi_count == g.steps_psi;
    const int n_a = win.alpha_count, n_p = win.psi_count;
    if (full_a || (best_ai > 0 && best_ai + 1 < n_a))
      da = ParabolaOffset(at(best_pi, (best_ai + n_a - 1) % n_a), at(best_pi, best_ai), at(best_pi, (best_ai + 1) % n_a));
    if (full_p || (best_pi > 0 && best_pi + 1 < n_p))
      dp = ParabolaOffset(at((best_pi + n_p - 1) % n_p, best_ai), at(best_pi, best_ai), at((best_pi + 1) % n_p, best_ai));
  }
  res.alpha = WrapAngle2Pi((res.alpha_index + da) * kTwoPi / g.steps_alpha);
  res.psi = WrapAngle2Pi((res.psi_index + dp) * kTwoPi / g.steps_psi);
  return res;
}

HomingMeasurement ToMeasurement(const MinWarpResult& result) {
  HomingMeasurement m;
  m.valid = true;
  m.home_angle = WrapAngle(result.alpha - result.psi + kPi);
  m.compass = WrapAngle(-result.psi);
  m.match_value = result.match_value;
  m.match_ratio = result.match_ratio;
  return m;
}

bool OnWindowEdge(const MinWarpResult& result, const SearchWindow& window) {
  const int n = result.steps_psi;
  if (n <= 0 || window.psi_count >= n || window.psi_count < 3) return false;
  const int offset = ((result.psi_index - window.psi_first) % n + n) % n;
  return offset == 0 || offset == window.psi_count - 1;
}

HomingMeasurement SearchMeasurement(const ScalePlaneStack& stack, const MinWarpOptions& options,
                                    const SearchWindow& window) {
  const MinWarpResult r = MinWarp(stack, options, window);
  HomingMeasurement m = ToMeasurement(r);
  if (options.reject_window_edge && OnWindowEdge(r, window)) m.valid = false;
  if (options.max_match_ratio > 0.0 && r.match_ratio > options.max_match_ratio) m.valid = false;
  return m;
}

HomingPrediction ExchangeViews(const HomingPrediction& p) {
  return {WrapAngle(p.home_angle + kPi - p.compass), WrapAngle(-p.compass)};
}

HomingMeasurement ExchangeViews(const HomingMeasurement& m) {
  HomingMeasurement r = m;
  r.home_angle = WrapAngle(m.home_angle + kPi - m.compass);
  r.compass = WrapAngle(-m.compass);
  return r;
}

HomingMeasurement CombineExchanged(const HomingMeasurement& forward, const HomingMeasurement& backward,
                                   const std::string& mode) {
  if (!forward.valid || !backward.valid) return forward.valid ? forward : backward;
  if (mode == "better") return backward.match_value < forward.match_value ? backward : forward;
  HomingMeasurement r = forward;
  r.home_angle = WrapAngle(forward.home_angle + 0.5 * AngleDiff(backward.home_angle, forward.home_angle));
  r.compass = WrapAngle(forward.compass + 0.5 * AngleDiff(backward.compass, forward.compass));
  r.match_value = 0.5 * (forward.match_value + backward.match_value);
  r.match_ratio = 0.5 * (forward.match_ratio + backward.match_ratio);
  return r;
}

HomingMeasurement MinWarpHome(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                              const std::optional<HomingPrediction>& prediction,
                              std::shared_ptr<const MinWarpGeometry> geometry) {
  const ScalePlaneStack forward = BuildScalePlanes(snapshot, current, options, geometry);
  HomingMeasurement m = SearchMeasurement(forward, options, MakeSearchWindow(options, prediction));
  if (options.exchange == "off") return m;
  std::optional<HomingPrediction> swapped;
  if (prediction) swapped = ExchangeViews(*prediction);
  const ScalePlaneStack backward = BuildScalePlanes(current, snapshot, options, forward.geometry_ptr());
  const HomingMeasurement b = SearchMeasurement(backward, options, MakeSearchWindow(options, swapped));
  return CombineExchanged(m, ExchangeViews(b), options.exchange);
}

}  // namespace meander::homing
