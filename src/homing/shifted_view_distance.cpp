#include "meander/homing/shifted_view_distance.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "meander/core/angles.hpp"

namespace meander::homing {

ShiftedDistance ShiftedViewDistance(const Panorama& a, const Panorama& b, int max_shift) {
  ShiftedDistance r;
  r.distance = std::numeric_limits<double>::infinity();
  if (a.empty() || a.width != b.width || a.height != b.height) return r;
  const int w = a.width;
  if (max_shift > (w - 1) / 2) max_shift = (w - 1) / 2;
  // d[k + max_shift]: mean |a(c) - b(c + k)|. A feature at azimuth φ in a's frame lies at
  // φ + θ_a − θ_b in b's: b's column c + k matches a's column c when k = (θ_a − θ_b) / Δ.
  std::vector<double> d(size_t(2 * max_shift + 1), 0.0);
  for (int k = -max_shift; k <= max_shift; ++k) {
    double sum = 0.0;
    for (int row = 0; row < a.height; ++row) {
      const float* pa = &a.pixels[size_t(row) * w];
      const float* pb = &b.pixels[size_t(row) * w];
      // Columns in order; b's column c + k wraps round once, at `split`.
      const int split = k >= 0 ? w - k : -k;
      const int first = k >= 0 ? k : k + w, second = first - w;
      for (int c = 0; c < split; ++c) sum += std::abs(double(pa[c]) - double(pb[c + first]));
      for (int c = split; c < w; ++c) sum += std::abs(double(pa[c]) - double(pb[c + second]));
    }
    d[size_t(k + max_shift)] = sum / (double(w) * a.height);
  }
  size_t best = 0;
  for (size_t i = 1; i < d.size(); ++i)
    if (d[i] < d[best]) best = i;
  double offset = 0.0;
  if (best > 0 && best + 1 < d.size()) {
    const double l = d[best - 1], m = d[best], h = d[best + 1];
    const double denom = l - 2.0 * m + h;
    if (denom > 0.0) offset = 0.5 * (l - h) / denom;
  }
  r.distance = d[best];
  r.compass = (double(best) - max_shift + offset) * kTwoPi / w;
  return r;
}

}  // namespace meander::homing
