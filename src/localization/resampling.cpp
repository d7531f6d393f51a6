#include "meander/localization/resampling.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meander::localization {

std::vector<double> NormalizeLogWeights(std::span<const double> log_weights) {
  const size_t n = log_weights.size();
  std::vector<double> w(n, 0.0);
  if (n == 0) return w;
  double lmax = -HUGE_VAL;
  for (double l : log_weights)
    if (std::isfinite(l)) lmax = std::max(lmax, l);
  if (!std::isfinite(lmax)) {
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(n));
    return w;
  }
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double l = log_weights[i];
    // +inf cannot occur (lmax is the largest finite value only if none is +inf): treat +inf and
    // NaN as "no support", the conservative reading of a broken likelihood.
    w[i] = (std::isfinite(l)) ? std::exp(l - lmax) : 0.0;
    sum += w[i];
  }
  for (double& x : w) x /= sum;  // sum >= 1: the maximum contributes exp(0)
  return w;
}

std::vector<int> LowVarianceIndices(std::span<const double> weights, double u) {
  const int m = static_cast<int>(weights.size());
  std::vector<int> idx;
  if (m == 0) return idx;
  idx.reserve(static_cast<size_t>(m));
  const double step = 1.0 / m;
  const double r = u * step;
  double c = weights[0];
  int i = 0;
  for (int k = 0; k < m; ++k) {
    const double target = r + k * step;
    // The i < m - 1 guard absorbs rounding when the weights sum to slightly less than 1.
    while (target > c && i < m - 1) c += weights[static_cast<size_t>(++i)];
    idx.push_back(i);
  }
  return idx;
}

ParticleCloud LowVarianceResample(const ParticleCloud& cloud, std::span<const double> weights,
                                  double u) {
  assert(weights.size() == static_cast<size_t>(cloud.size()));
  const std::vector<int> idx = LowVarianceIndices(weights, u);
  std::vector<Particle> out;
  out.reserve(idx.size());
  const double w = idx.empty() ? 0.0 : 1.0 / static_cast<double>(idx.size());
  for (int i : idx) {
    Particle p = cloud[i];
    p.w = w;
    out.push_back(p);
  }
  return ParticleCloud(std::move(out));
}

}  // namespace meander::localization
