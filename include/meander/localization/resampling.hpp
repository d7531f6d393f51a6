#pragma once
// Low-variance (systematic) resampling, Thrun, Burgard & Fox, Probabilistic Robotics, p. 110
// (paper §3.5): one uniform draw r ∈ [0, 1/M), then the particles at the cumulative weights
// r + m/M, m = 0..M−1. Keeps M, unbiased (expected copies of particle i = M w_i), and — unlike
// independent draws — adds little variance.

#include <span>
#include <vector>

#include "meander/localization/particle_cloud.hpp"

namespace meander::localization {

// Turns unnormalised log weights into normalised weights by log-sum-exp (max subtracted, so that
// e^600 neither overflows nor all weights underflow). If no entry is finite (all −inf or NaN),
// returns uniform weights: a measurement that contradicts every particle carries no information
// the filter can use.
std::vector<double> NormalizeLogWeights(std::span<const double> log_weights);

// Resamples `cloud` by the normalised `weights` (size = cloud size). u in [0, 1) is the one
// uniform draw (the caller takes it from its Rng, so that a replay can reuse it). The result has
// the same size, all weights 1/M.
ParticleCloud LowVarianceResample(const ParticleCloud& cloud, std::span<const double> weights,
                                  double u);

// Indices chosen by low-variance resampling (the core of the function above; for tests).
std::vector<int> LowVarianceIndices(std::span<const double> weights, double u);

}  // namespace meander::localization
