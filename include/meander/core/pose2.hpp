#pragma once
// A planar rigid pose (x, y, theta): position in metres, heading in radians (wrapped to [-pi, pi)).

#include <Eigen/Core>
#include <cmath>
#include <ostream>

#include "meander/core/angles.hpp"

namespace meander {

struct Pose2 {
  double x = 0.0;      // [m]
  double y = 0.0;      // [m]
  double theta = 0.0;  // [rad], counter-clockwise from the world x axis

  Pose2() = default;
  Pose2(double x_, double y_, double theta_) : x(x_), y(y_), theta(theta_) {}

  Eigen::Vector2d position() const { return {x, y}; }

  // this ∘ other: other expressed in this pose's frame, mapped to the world.
  Pose2 operator*(const Pose2& other) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y,
            WrapAngle(theta + other.theta)};
  }
  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, WrapAngle(-theta)};
  }
  // A point given in this pose's frame, in world coordinates.
  Eigen::Vector2d Transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  double DistanceTo(const Pose2& o) const { return std::hypot(o.x - x, o.y - y); }
};

inline std::ostream& operator<<(std::ostream& os, const Pose2& p) {
  return os << "Pose2(" << p.x << ", " << p.y << ", " << p.theta << ")";
}

}  // namespace meander
