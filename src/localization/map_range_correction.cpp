#include "meander/localization/map_range_correction.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "meander/localization/internal/log_add_exp.hpp"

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

namespace {

// Beyond 4σ the Gaussian term is below the outlier floor anyway: a cap keeps the arithmetic finite.
double FarDistance(const MapRangeParameters& parameters) { return 4.0 * parameters.sigma + parameters.gate; }

}  // namespace

bool MapReadingUsable(const LikelihoodField& field, const Pose2& mean, const RangeReading& r,
                      const MapRangeParameters& parameters) {
  if (!r.hit || !std::isfinite(r.range)) return false;
  if (parameters.ray_cast) {
    const double expected = RayCastRange(field, mean, r.bearing, parameters.range_max);
    return expected < parameters.range_max && std::abs(expected - r.range) <= parameters.gate;
  }
  return field.DistanceAt(BeamEnd(mean, r), FarDistance(parameters)) <= parameters.gate;
}

int CountUsableMapReadings(const ParticleCloud& current, const RangeScan& scan, const LikelihoodField& field,
                           const MapRangeParameters& parameters) {
  if (field.width <= 0 || field.height <= 0) return 0;
  const Pose2 mean = current.Estimate();
  int used = 0;
  for (const RangeReading& r : scan.readings) used += MapReadingUsable(field, mean, r, parameters);
  return used;
}

int AddMapRangeLogWeights(const ParticleCloud& current, const RangeScan& scan, const LikelihoodField& field,
                          const MapRangeParameters& parameters, std::span<double> log_weights) {
  assert(log_weights.size() == static_cast<size_t>(current.size()));
  if (field.width <= 0 || field.height <= 0) return 0;
  const std::span<const Particle> ps = current.particles();
  const Pose2 mean = current.Estimate();
  const double far = FarDistance(parameters);
  const double inv_var = 1.0 / (parameters.sigma * parameters.sigma);
  const double log_in = std::log1p(-parameters.outlier), log_out = std::log(parameters.outlier);
  int used = 0;
  for (const RangeReading& r : scan.readings) {
    if (!MapReadingUsable(field, mean, r, parameters)) continue;
    ++used;
    for (size_t i = 0; i < ps.size(); ++i) {
      const double e = parameters.ray_cast
                           ? std::min(std::abs(r.range - RayCastRange(field, ps[i].pose(), r.bearing, parameters.range_max)), far)
                           : field.DistanceAt(BeamEnd(ps[i].pose(), r), far);
      log_weights[i] += internal::LogAddExp(log_in - 0.5 * e * e * inv_var, log_out);
    }
  }
  return used;
}

}  // namespace meander::localization
