#include "meander/localization/homing_correction.hpp"

#include "meander/core/angles.hpp"
#include "meander/localization/internal/fast_exp.hpp"
#include "meander/localization/internal/log_add_exp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meander::localization {
namespace {

// The O(M²) part of one landmark, on plain arrays: the per-particle trigonometry is done once
// outside, so that the inner loop over (i, j) needs only multiply-adds, one square root, one
// division and one (vectorised) exp.
struct KernelArgs {
  size_t m = 0, n = 0;                      // current particles i, landmark particles j
  const double *px, *py, *ca, *sa, *kcf, *ksf;  // per i: position; cos/sin(θ_i + θ_C); κ_H cos/sin(θ_i + θ_H)
  const double *lx, *ly, *lkc, *lks;          // per j: position; κ_C cos/sin θ_j
  const double* lmult;                        // per j: number of identical landmark particles
  double* s;                                  // n scratch values
  double* log_sum;                            // out, per i: log Σ_j p_ij
  double bound;                               // upper bound of the exponents, see below
  bool use_bound;
};

template <bool kUseHome, bool kUseCompass>
[[gnu::always_inline]] inline void Kernel(const KernelArgs& a) {
  double* sv = a.s;
  for (size_t i = 0; i < a.m; ++i) {
    const double px = a.px[i], py = a.py[i], ca = a.ca[i], sa = a.sa[i];
    const double kcf = a.kcf[i], ksf = a.ksf[i];
    for (size_t j = 0; j < a.n; ++j) {
      double v = 0.0;
      // κ_C cos Δ_C = κ_C cos((θ_i + θ_C) − θ_j) = cos a · κ_C cos θ_j + sin a · κ_C sin θ_j.
      if constexpr (kUseCompass) v += ca * a.lkc[j] + sa * a.lks[j];
      if constexpr (kUseHome) {
        // κ_H cos Δ_H = κ_H (cos f, sin f) · (Δx, Δy) / |(Δx, Δy)|, f = θ_i + θ_H: the paper's
        // footnote 3 (a square root instead of atan2 in the inner loop).
        const double dx = a.lx[j] - px, dy = a.ly[j] - py;
        const double r2 = dx * dx + dy * dy;
        // A landmark particle on top of the current one gives no direction: cos Δ_H = 0.
        const double inv = r2 > 0.0 ? 1.0 / std::sqrt(r2) : 0.0;
        v += (kcf * dx + ksf * dy) * inv;
      }
      sv[j] = v;
    }
    // log Σ_j exp(s_j) = shift + log Σ_j exp(s_j − shift). The shift is the bound κ_H + κ_C
    // (both cosines <= 1), so that one pass suffices and s_j − shift ∈ [−2 bound, 0]; when
    // 2 bound would leave FastExp's range the row maximum is used, with std::exp.
    double shift = a.bound;
    if (a.use_bound) {
      for (size_t j = 0; j < a.n; ++j) sv[j] = a.lmult[j] * internal::FastExpNonPositive(sv[j] - shift);
    } else {
      shift = -HUGE_VAL;
      for (size_t j = 0; j < a.n; ++j) shift = std::max(shift, sv[j]);
      for (size_t j = 0; j < a.n; ++j) sv[j] = a.lmult[j] * std::exp(sv[j] - shift);
    }
    // Four partial sums in a fixed order: vectorisable and still deterministic (a reassociated
    // reduction would depend on the vector width).
    double acc[4] = {0.0, 0.0, 0.0, 0.0};
    size_t j = 0;
    for (; j + 4 <= a.n; j += 4) {
      acc[0] += sv[j];
      acc[1] += sv[j + 1];
      acc[2] += sv[j + 2];
      acc[3] += sv[j + 3];
    }
    for (; j < a.n; ++j) acc[0] += sv[j];
    a.log_sum[i] = shift + std::log((acc[0] + acc[1]) + (acc[2] + acc[3]));
  }
}

// One AVX2 clone besides the baseline, picked at load time. Only wider vectors, no FMA (and ISO
// C++ mode keeps contraction off), so both clones give bit-identical results: runs stay
// reproducible across machines.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && !defined(MEANDER_NO_TARGET_CLONES)
__attribute__((target_clones("avx2", "default")))
#endif
void RunKernel(const KernelArgs& a, HomingCue cue) {
  switch (cue) {
    case HomingCue::kCompass: Kernel<false, true>(a); break;
    case HomingCue::kHomeVector: Kernel<true, false>(a); break;
    case HomingCue::kBoth: Kernel<true, true>(a); break;
  }
}

// log(2π I0(κ)): the von Mises normaliser; I0 asymptotically beyond where it overflows.
double LogVonMisesNormaliser(double kappa) {
  const double log_i0 = kappa < 500.0 ? std::log(std::cyl_bessel_i(0.0, kappa))
                                      : kappa - 0.5 * std::log(2.0 * kPi * kappa) + std::log1p(1.0 / (8.0 * kappa));
  return std::log(2.0 * kPi) + log_i0;
}

// The mixture: log((1 − ε) L_i + ε U) with L_i = exp(out_i) / (N Z), U = (2π)^−k, k = cues used.
struct MixtureTerms {
  double log_inlier;   // log(1 − ε)
  double log_nz;       // log(N Z)
  double log_uniform;  // log(ε U)
};
MixtureTerms Mixture(HomingCue cue, size_t landmark_particles, double kappa_home, double kappa_compass,
                     double outlier) {
  const bool home = cue != HomingCue::kCompass, compass = cue != HomingCue::kHomeVector;
  return {std::log1p(-outlier),
          std::log(double(landmark_particles)) + (home ? LogVonMisesNormaliser(kappa_home) : 0.0) +
              (compass ? LogVonMisesNormaliser(kappa_compass) : 0.0),
          std::log(outlier) - double(int(home) + int(compass)) * std::log(2.0 * kPi)};
}

void AddLogWeightsImpl(const ParticleCloud& current, const ParticleCloud& landmark,
                       const homing::HomingMeasurement& meas, HomingCue cue, double kappa_home,
                       double kappa_compass, std::span<double> log_weights, double outlier) {
  const size_t m = static_cast<size_t>(current.size());
  // Landmark clouds are stored right after a correction, i.e. resampled: low-variance
  // resampling writes the copies of a particle next to each other, often only a few dozen
  // distinct ones. Each run of identical particles becomes one term times its count (eq. 6 is
  // a sum over j; eq. 4 gives every landmark particle the same probability 1/M, so the stored
  // weights are not used). A count of 1 multiplies exactly: no duplicates, same bits.
  const std::span<const Particle> lp = landmark.particles();
  std::vector<size_t> first;  // start of each run
  for (size_t j = 0; j < lp.size(); ++j)
    if (j == 0 || lp[j].x != lp[j - 1].x || lp[j].y != lp[j - 1].y || lp[j].theta != lp[j - 1].theta)
      first.push_back(j);
  const size_t n = first.size();
  // One allocation for all arrays: 6 per current particle, out, 5 per landmark term, scratch.
  std::vector<double> buf(7 * m + 6 * n);
  double* b = buf.data();
  KernelArgs a;
  a.m = m;
  a.n = n;
  double *px = b, *py = b + m, *ca = b + 2 * m, *sa = b + 3 * m, *kcf = b + 4 * m, *ksf = b + 5 * m;
  double* out = b + 6 * m;
  double *lx = b + 7 * m, *ly = lx + n, *lkc = lx + 2 * n, *lks = lx + 3 * n, *lmult = lx + 4 * n,
         *scratch = lx + 5 * n;
  for (size_t i = 0; i < m; ++i) {
    const Particle& p = current[static_cast<int>(i)];
    px[i] = p.x;
    py[i] = p.y;
    ca[i] = std::cos(p.theta + meas.compass);
    sa[i] = std::sin(p.theta + meas.compass);
    kcf[i] = kappa_home * std::cos(p.theta + meas.home_angle);
    ksf[i] = kappa_home * std::sin(p.theta + meas.home_angle);
  }
  for (size_t u = 0; u < n; ++u) {
    const Particle& p = lp[first[u]];
    lx[u] = p.x;
    ly[u] = p.y;
    lkc[u] = kappa_compass * std::cos(p.theta);
    lks[u] = kappa_compass * std::sin(p.theta);
    lmult[u] = static_cast<double>((u + 1 < n ? first[u + 1] : lp.size()) - first[u]);
  }
  a.px = px; a.py = py; a.ca = ca; a.sa = sa; a.kcf = kcf; a.ksf = ksf;
  a.lx = lx; a.ly = ly; a.lkc = lkc; a.lks = lks; a.lmult = lmult;
  a.s = scratch;
  a.log_sum = out;
  a.bound = (cue != HomingCue::kCompass ? kappa_home : 0.0) +
            (cue != HomingCue::kHomeVector ? kappa_compass : 0.0);
  a.use_bound = 2.0 * a.bound <= 700.0;
  RunKernel(a, cue);
  if (outlier <= 0.0) {
    for (size_t i = 0; i < m; ++i) log_weights[i] += out[i];
    return;
  }
  const MixtureTerms t = Mixture(cue, lp.size(), kappa_home, kappa_compass, outlier);
  for (size_t i = 0; i < m; ++i) {
    log_weights[i] += internal::LogAddExp(t.log_inlier + out[i] - t.log_nz, t.log_uniform);
  }
}

}  // namespace

void AddHomingLogWeights(const ParticleCloud& current, const LandmarkMeasurement& m,
                         double kappa_home, double kappa_compass, std::span<double> log_weights,
                         double outlier) {
  assert(log_weights.size() == static_cast<size_t>(current.size()));
  if (!m.measurement.valid || m.landmark == nullptr || m.landmark->empty()) return;
  // A broken homing result (NaN angle) would turn every weight into NaN: it carries nothing.
  if (!std::isfinite(m.measurement.home_angle) || !std::isfinite(m.measurement.compass)) return;
  AddLogWeightsImpl(current, *m.landmark, m.measurement, m.cue, kappa_home, kappa_compass,
                    log_weights, outlier);
}

bool HomingResultExplained(const ParticleCloud& current, const LandmarkMeasurement& m, double kappa_home,
                           double kappa_compass, double outlier) {
  if (outlier <= 0.0 || !m.measurement.valid || m.landmark == nullptr || m.landmark->empty()) return true;
  if (!std::isfinite(m.measurement.home_angle) || !std::isfinite(m.measurement.compass)) return true;
  std::vector<double> out(static_cast<size_t>(current.size()), 0.0);
  AddLogWeightsImpl(current, *m.landmark, m.measurement, m.cue, kappa_home, kappa_compass, out, 0.0);
  const MixtureTerms t = Mixture(m.cue, size_t(m.landmark->size()), kappa_home, kappa_compass, outlier);
  const double best = *std::max_element(out.begin(), out.end());
  return t.log_inlier + best - t.log_nz >= t.log_uniform;
}

std::vector<double> HomingLogWeights(const ParticleCloud& current,
                                     std::span<const LandmarkMeasurement> measurements,
                                     double kappa_home, double kappa_compass, double outlier) {
  std::vector<double> lw(static_cast<size_t>(current.size()), 0.0);
  for (const LandmarkMeasurement& m : measurements)
    AddHomingLogWeights(current, m, kappa_home, kappa_compass, lw, outlier);
  return lw;
}

}  // namespace meander::localization
