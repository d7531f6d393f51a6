#include "meander/localization/range_correction.hpp"

#include <cassert>
#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::localization {

double ExpectedRange(const Pose2& pose, double bearing, const WallLine& wall, double range_max) {
  const double len = wall.direction.norm();
  if (!(len > 0.0)) return range_max;
  // Unit normal of the line; h = signed distance of the beam origin from the line.
  const Eigen::Vector2d n(-wall.direction.y() / len, wall.direction.x() / len);
  const double h = n.dot(pose.position() - wall.point);
  const double phi = pose.theta + bearing;
  const double nd = n.x() * std::cos(phi) + n.y() * std::sin(phi);
  // The beam reaches the line at t = -h / (n·d) when it points toward it (t > 0).
  if (nd == 0.0) return range_max;
  const double t = -h / nd;
  if (t < 0.0 || t > range_max) return range_max;
  return t;
}

RangeScan WallSideBeams(const RangeScan& scan, bool left) {
  RangeScan out;
  out.stamp = scan.stamp;
  for (const RangeReading& r : scan.readings) {
    const double b = WrapAngle(r.bearing);
    if ((b > 0) != left) continue;
    if (std::abs(std::sin(b)) < std::sin(DegToRad(45.0))) continue;
    out.readings.push_back(r);
  }
  return out;
}

void AddRangeLogWeights(const ParticleCloud& current, const RangeScan& scan, const WallLine& wall,
                        double sigma_range, double range_max, double gate, std::span<double> log_weights) {
  assert(log_weights.size() == static_cast<size_t>(current.size()));
  const double inv_var = 1.0 / (sigma_range * sigma_range);
  const std::span<const Particle> ps = current.particles();
  const Pose2 mean = current.Estimate();
  for (const RangeReading& r : scan.readings) {
    if (!r.hit || !std::isfinite(r.range)) continue;
    if (gate > 0.0 && std::abs(r.range - ExpectedRange(mean, r.bearing, wall, range_max)) > gate) continue;
    for (size_t i = 0; i < ps.size(); ++i) {
      const double e = r.range - ExpectedRange(ps[i].pose(), r.bearing, wall, range_max);
      log_weights[i] -= 0.5 * e * e * inv_var;
    }
  }
}

}  // namespace meander::localization
