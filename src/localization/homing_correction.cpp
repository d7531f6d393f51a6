#include "meander/localization/homing_correction.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meander::localization {
namespace {

// The landmark cloud in structure-of-arrays form with the per-particle trigonometry done once:
// the inner loop over (i, j) then needs only multiply-adds, one square root and one exp.
struct LandmarkArrays {
  std::vector<double> x, y, kcos, ksin;  // position; κ_C cos θ_j, κ_C sin θ_j
};

template <bool kUseHome, bool kUseCompass>
void AddLogWeightsImpl(const ParticleCloud& current, const ParticleCloud& landmark,
                       const homing::HomingMeasurement& m, double kappa_home,
                       double kappa_compass, std::span<double> log_weights) {
  const size_t n = static_cast<size_t>(landmark.size());
  LandmarkArrays l;
  l.x.resize(n);
  l.y.resize(n);
  l.kcos.resize(n);
  l.ksin.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const Particle& p = landmark[static_cast<int>(j)];
    l.x[j] = p.x;
    l.y[j] = p.y;
    l.kcos[j] = kappa_compass * std::cos(p.theta);
    l.ksin[j] = kappa_compass * std::sin(p.theta);
  }
  std::vector<double> s(n);
  const std::span<const Particle> cur = current.particles();
  for (size_t i = 0; i < cur.size(); ++i) {
    const Particle& p = cur[i];
    // cos Δ_C = cos((θ_i + θ_C) − θ_j) = cos a cos θ_j + sin a sin θ_j.
    const double a = p.theta + m.compass;
    const double ca = std::cos(a), sa = std::sin(a);
    // cos Δ_H = cos((θ_i + θ_H) − β_ij) = (cos f, sin f) · (Δx, Δy) / |(Δx, Δy)|: footnote 3.
    const double f = p.theta + m.home_angle;
    const double kcf = kappa_home * std::cos(f), ksf = kappa_home * std::sin(f);
    double smax = -HUGE_VAL;
    for (size_t j = 0; j < n; ++j) {
      double v = 0.0;
      if constexpr (kUseCompass) v += ca * l.kcos[j] + sa * l.ksin[j];
      if constexpr (kUseHome) {
        const double dx = l.x[j] - p.x, dy = l.y[j] - p.y;
        const double r2 = dx * dx + dy * dy;
        // A landmark particle on top of the current one gives no direction: cos Δ_H = 0.
        const double inv = r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
        v += (kcf * dx + ksf * dy) * inv;
      }
      s[j] = v;
      smax = std::max(smax, v);
    }
    // log Σ_j exp(s_j) by log-sum-exp: with κ = 100 the terms reach e^200.
    double sum = 0.0;
    for (size_t j = 0; j < n; ++j) sum += std::exp(s[j] - smax);
    log_weights[i] += smax + std::log(sum);
  }
}

}  // namespace

void AddHomingLogWeights(const ParticleCloud& current, const LandmarkMeasurement& m,
                         double kappa_home, double kappa_compass, std::span<double> log_weights) {
  assert(log_weights.size() == static_cast<size_t>(current.size()));
  if (!m.measurement.valid || m.landmark == nullptr || m.landmark->empty()) return;
  switch (m.cue) {
    case HomingCue::kCompass:
      AddLogWeightsImpl<false, true>(current, *m.landmark, m.measurement, kappa_home,
                                     kappa_compass, log_weights);
      break;
    case HomingCue::kHomeVector:
      AddLogWeightsImpl<true, false>(current, *m.landmark, m.measurement, kappa_home,
                                     kappa_compass, log_weights);
      break;
    case HomingCue::kBoth:
      AddLogWeightsImpl<true, true>(current, *m.landmark, m.measurement, kappa_home,
                                    kappa_compass, log_weights);
      break;
  }
}

std::vector<double> HomingLogWeights(const ParticleCloud& current,
                                     std::span<const LandmarkMeasurement> measurements,
                                     double kappa_home, double kappa_compass) {
  std::vector<double> lw(static_cast<size_t>(current.size()), 0.0);
  for (const LandmarkMeasurement& m : measurements)
    AddHomingLogWeights(current, m, kappa_home, kappa_compass, lw);
  return lw;
}

}  // namespace meander::localization
