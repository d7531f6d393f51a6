#include "meander/localization/map_range_correction.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meander::localization {

int AddMapRangeLogWeights(const ParticleCloud& current, const RangeScan& scan, const LikelihoodField& field,
                          const MapRangeParameters& parameters, std::span<double> log_weights) {
  assert(log_weights.size() == static_cast<size_t>(current.size()));
  if (field.width <= 0 || field.height <= 0) return 0;
  const std::span<const Particle> ps = current.particles();
  const Pose2 mean = current.Estimate();
  // Beyond 4σ the Gaussian term is below the outlier floor anyway: a cap keeps the arithmetic finite.
  const double far = 4.0 * parameters.sigma + parameters.gate;
  const double inv_var = 1.0 / (parameters.sigma * parameters.sigma);
  const double log_in = std::log1p(-parameters.outlier), log_out = std::log(parameters.outlier);
  int used = 0;
  for (const RangeReading& r : scan.readings) {
    if (!r.hit || !std::isfinite(r.range)) continue;
    if (field.DistanceAt(BeamEnd(mean, r), far) > parameters.gate) continue;
    ++used;
    for (size_t i = 0; i < ps.size(); ++i) {
      const double d = field.DistanceAt(BeamEnd(ps[i].pose(), r), far);
      const double a = log_in - 0.5 * d * d * inv_var;
      const double hi = std::max(a, log_out), lo = std::min(a, log_out);
      log_weights[i] += hi + std::log1p(std::exp(lo - hi));
    }
  }
  return used;
}

}  // namespace meander::localization
