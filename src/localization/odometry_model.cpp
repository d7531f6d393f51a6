#include "meander/localization/odometry_model.hpp"

#include <cassert>
#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::localization {

Pose2 DiffDriveMotion(const Pose2& pose, double ds_left, double ds_right, double axle) {
  const double ds = 0.5 * (ds_right + ds_left);
  const double dtheta = (ds_right - ds_left) / axle;
  const double mid = pose.theta + 0.5 * dtheta;
  return {pose.x + ds * std::cos(mid), pose.y + ds * std::sin(mid), WrapAngle(pose.theta + dtheta)};
}

Eigen::Matrix<double, 3, 2> DiffDriveJacobian(const Pose2& pose, double ds_left, double ds_right,
                                              double axle) {
  // Siegwart & Nourbakhsh §5.2.4, eq. (5.9), with the columns ordered (left, right).
  const double ds = 0.5 * (ds_right + ds_left);
  const double dtheta = (ds_right - ds_left) / axle;
  const double mid = pose.theta + 0.5 * dtheta;
  const double c = std::cos(mid), s = std::sin(mid);
  const double k = ds / (2.0 * axle);
  Eigen::Matrix<double, 3, 2> f;
  f << 0.5 * c + k * s, 0.5 * c - k * s,  //
      0.5 * s - k * c, 0.5 * s + k * c,   //
      -1.0 / axle, 1.0 / axle;
  return f;
}

void PredictCloud(ParticleCloud& cloud, double ds_left, double ds_right, double k_odo,
                  double axle, std::span<const double> z) {
  assert(z.size() >= 2 * static_cast<size_t>(cloud.size()));
  // C_Δs^½ is diagonal: the standard deviations of the two wheel distances.
  const double sd_l = std::sqrt(k_odo * std::abs(ds_left));
  const double sd_r = std::sqrt(k_odo * std::abs(ds_right));
  const double ds = 0.5 * (ds_right + ds_left);
  const double dtheta = (ds_right - ds_left) / axle;
  const double k = ds / (2.0 * axle);
  std::span<Particle> ps = cloud.mutable_particles();
  for (size_t i = 0; i < ps.size(); ++i) {
    Particle& p = ps[i];
    const double mid = p.theta + 0.5 * dtheta;
    const double c = std::cos(mid), s = std::sin(mid);
    // x = f(x, Δs) + F_Δs C^½ z; F_Δs is evaluated at the particle's own pose (§3.2).
    const double zl = sd_l * z[2 * i], zr = sd_r * z[2 * i + 1];
    p.x += ds * c + (0.5 * c + k * s) * zl + (0.5 * c - k * s) * zr;
    p.y += ds * s + (0.5 * s - k * c) * zl + (0.5 * s + k * c) * zr;
    p.theta = WrapAngle(p.theta + dtheta + (zr - zl) / axle);
  }
}

}  // namespace meander::localization
