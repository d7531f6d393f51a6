#include "meander/localization/map_range_correction.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meander::localization {

double RayCastRange(const LikelihoodField& field, const Pose2& pose, double bearing, double range_max) {
  const double a = pose.theta + bearing, step = 0.5 * field.resolution;
  const double cx = std::cos(a), sy = std::sin(a);
  for (double t = 0.0; t <= range_max; t += step) {
    const double fc = (pose.x + t * cx - field.origin_x) / field.resolution;
    const double fr = (pose.y + t * sy - field.origin_y) / field.resolution;
    if (!(fc >= 0.0 && fr >= 0.0 && fc < field.width && fr < field.height)) return range_max;
    if (field.distance[static_cast<size_t>(int(fr)) * static_cast<size_t>(field.width) + static_cast<size_t>(int(fc))] == 0.0f)
      return t;
  }
  return range_max;
}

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
    if (parameters.ray_cast) {
      const double expected = RayCastRange(field, mean, r.bearing, parameters.range_max);
      if (expected >= parameters.range_max || std::abs(expected - r.range) > parameters.gate) continue;
      ++used;
      for (size_t i = 0; i < ps.size(); ++i) {
        const double e = std::min(std::abs(r.range - RayCastRange(field, ps[i].pose(), r.bearing, parameters.range_max)), far);
        const double a = log_in - 0.5 * e * e * inv_var;
        const double hi = std::max(a, log_out), lo = std::min(a, log_out);
        log_weights[i] += hi + std::log1p(std::exp(lo - hi));
      }
      continue;
    }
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
