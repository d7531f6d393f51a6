#pragma once
// A target lane in the robot's map frame (paper §4.2, Fig. 5): a start point (x0, y0) and the
// lane angle beta. Robot side: everything here is about estimates, never the truth.

#include <Eigen/Core>
#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/pose2.hpp"

namespace meander::control {

struct Lane {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // (x0, y0) [m]
  double angle = 0.0;                                // beta [rad], the driving direction

  Eigen::Vector2d direction() const { return {std::cos(angle), std::sin(angle)}; }
  // Unit normal to the left of the driving direction.
  Eigen::Vector2d left_normal() const { return {-std::sin(angle), std::cos(angle)}; }

  // Signed perpendicular distance of a position from the lane, positive to the left:
  // u = (y - y0) cos beta - (x - x0) sin beta (§4.2).
  double Offset(const Eigen::Vector2d& p) const { return left_normal().dot(p - start); }
  // Distance travelled along the lane from its start [m].
  double Along(const Eigen::Vector2d& p) const { return direction().dot(p - start); }

  // The parallel lane `distance` to the left (negative: to the right), driven the other way
  // when `reverse` (the next lane of a meander, §4.1). Its start is the foot of `at` on it.
  Lane Parallel(double distance, bool reverse, const Eigen::Vector2d& at) const {
    Lane l;
    l.angle = reverse ? WrapAngle(angle + kPi) : angle;
    const Eigen::Vector2d base = start + distance * left_normal();
    l.start = base + direction() * direction().dot(at - base);
    return l;
  }
};

// Steering angle toward the sliding target L ahead on the lane (§4.2):
//   alpha = atan2(L, u),  gamma = wrap(pi/2 + theta - alpha - beta).
// gamma > 0 means the robot points left of where it should go (it must turn right).
inline double LaneSteeringAngle(const Lane& lane, const Pose2& estimate, double lookahead) {
  const double u = lane.Offset(estimate.position());
  const double alpha = std::atan2(lookahead, u);
  return WrapAngle(kPi / 2 + estimate.theta - alpha - lane.angle);
}

// Steering angle of the lane-switch controller (§4.2): only the direction is controlled,
// gamma = wrap(theta - beta).
inline double HeadingSteeringAngle(double heading, const Pose2& estimate) {
  return WrapAngle(estimate.theta - heading);
}

}  // namespace meander::control
