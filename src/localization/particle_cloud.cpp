#include "meander/localization/particle_cloud.hpp"

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::localization {

ParticleCloud ParticleCloud::AtPose(const Pose2& pose, int num_particles) {
  const double w = num_particles > 0 ? 1.0 / num_particles : 0.0;
  return ParticleCloud(std::vector<Particle>(static_cast<size_t>(std::max(num_particles, 0)),
                                             Particle{pose.x, pose.y, WrapAngle(pose.theta), w}));
}

Pose2 ParticleCloud::Estimate() const {
  double sw = 0.0, sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
  for (const Particle& p : particles_) {
    sw += p.w;
    sx += p.w * p.x;
    sy += p.w * p.y;
    ss += p.w * std::sin(p.theta);
    sc += p.w * std::cos(p.theta);
  }
  if (!(sw > 0.0)) return {};
  const double theta = (ss == 0.0 && sc == 0.0) ? 0.0 : WrapAngle(std::atan2(ss, sc));
  return {sx / sw, sy / sw, theta};
}

Eigen::Matrix2d ParticleCloud::PositionCovariance() const {
  double sw = 0.0, mx = 0.0, my = 0.0;
  for (const Particle& p : particles_) {
    sw += p.w;
    mx += p.w * p.x;
    my += p.w * p.y;
  }
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  if (!(sw > 0.0)) return c;
  mx /= sw;
  my /= sw;
  for (const Particle& p : particles_) {
    const double dx = p.x - mx, dy = p.y - my;
    c(0, 0) += p.w * dx * dx;
    c(0, 1) += p.w * dx * dy;
    c(1, 1) += p.w * dy * dy;
  }
  c /= sw;
  c(1, 0) = c(0, 1);
  return c;
}

double ParticleCloud::EllipseArea() const {
  const Eigen::Matrix2d c = PositionCovariance();
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  return det > 0.0 ? kPi * std::sqrt(det) : 0.0;
}

double ParticleCloud::HeadingSpread() const {
  double sw = 0.0, ss = 0.0, sc = 0.0;
  for (const Particle& p : particles_) {
    sw += p.w;
    ss += p.w * std::sin(p.theta);
    sc += p.w * std::cos(p.theta);
  }
  if (!(sw > 0.0)) return 0.0;
  const double r = std::min(1.0, std::hypot(ss, sc) / sw);
  return r > 0.0 ? std::sqrt(-2.0 * std::log(r)) : kPi;
}

void ParticleCloud::NormalizeWeights() {
  double sw = 0.0;
  for (const Particle& p : particles_) sw += p.w;
  if (particles_.empty()) return;
  if (!(sw > 0.0) || !std::isfinite(sw)) {
    for (Particle& p : particles_) p.w = 1.0 / static_cast<double>(particles_.size());
    return;
  }
  for (Particle& p : particles_) p.w /= sw;
}

std::ostream& operator<<(std::ostream& os, const ParticleCloud& c) {
  const Pose2 e = c.Estimate();
  const Eigen::Matrix2d cov = c.PositionCovariance();
  return os << "ParticleCloud(M=" << c.size() << ", mean " << e << ", sd_x " << std::sqrt(cov(0, 0))
            << ", sd_y " << std::sqrt(cov(1, 1)) << ", sd_theta " << c.HeadingSpread() << ")";
}

}  // namespace meander::localization
