#include "meander/sim/diff_drive.hpp"

#include <cmath>

namespace meander::sim {

Pose2 IntegrateArc(const Pose2& pose, double ds_left, double ds_right, double axle) {
  const double ds = 0.5 * (ds_left + ds_right);
  const double dtheta = (ds_right - ds_left) / axle;
  double dx, dy;
  if (std::abs(dtheta) < 1e-12) {
    // Straight: the limit of the arc formula; avoids dividing by a vanishing angle.
    dx = ds * std::cos(pose.theta);
    dy = ds * std::sin(pose.theta);
  } else {
    // Arc of radius R = ds / dtheta about the instantaneous centre of rotation.
    const double r = ds / dtheta;
    dx = r * (std::sin(pose.theta + dtheta) - std::sin(pose.theta));
    dy = -r * (std::cos(pose.theta + dtheta) - std::cos(pose.theta));
  }
  return {pose.x + dx, pose.y + dy, WrapAngle(pose.theta + dtheta)};
}

}  // namespace meander::sim
