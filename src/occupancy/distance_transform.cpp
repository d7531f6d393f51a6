#include "meander/occupancy/distance_transform.hpp"

#include <cassert>
#include <cmath>
#include <limits>

namespace meander::occupancy {
namespace {

// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher, "Distance Transforms of
// Sampled Functions"): d[q] = min_p (q - p)^2 + f[p]. Infinite entries never become parabolas.
void Transform1D(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                 std::vector<double>& z) {
  const int n = int(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates everywhere
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = inf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const int p = v[j];
    d[q] = double(q - p) * (q - p) + f[p];
  }
}

}  // namespace

std::vector<float> DistanceToMask(const GridGeometry& g, const std::vector<uint8_t>& mask) {
  assert(mask.size() == g.size());
  const double inf = std::numeric_limits<double>::infinity();
  const int w = g.width, h = g.height;
  std::vector<double> sq(g.size(), inf);
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) sq[i] = 0.0;
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Columns first (along y), then rows (along x).
  f.resize(h);
  d.resize(h);
  for (int c = 0; c < w; ++c) {
    for (int r = 0; r < h; ++r) f[r] = sq[g.Index(c, r)];
    Transform1D(f, d, v, z);
    for (int r = 0; r < h; ++r) sq[g.Index(c, r)] = d[r];
  }
  f.resize(w);
  d.resize(w);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) f[c] = sq[g.Index(c, r)];
    Transform1D(f, d, v, z);
    for (int c = 0; c < w; ++c) sq[g.Index(c, r)] = d[c];
  }
  std::vector<float> out(g.size());
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = std::isfinite(sq[i]) ? float(std::sqrt(sq[i]) * g.resolution) : std::numeric_limits<float>::infinity();
  return out;
}

}  // namespace meander::occupancy
