#include "meander/control/lane_controller.hpp"

#include <algorithm>
#include <cmath>

namespace meander::control {

WheelCommand SteeringController::Command(double gamma, double dt) {
  integral_ += gamma * dt;
  const double steer = options_.k_p * gamma + options_.k_i * integral_;
  return {options_.v0 + steer, options_.v0 - steer};
}

WheelCommand TurnOnSpot(double target_heading, const Pose2& estimate, double turn_speed,
                        double half_axle, double dt) {
  const double remaining = AngleDiff(target_heading, estimate.theta);
  // Wheel speed that covers the remaining angle in exactly one cycle, capped at turn_speed.
  const double v = std::min(turn_speed, std::abs(remaining) * half_axle / dt);
  if (remaining >= 0.0) return {-v, v};
  return {v, -v};
}

}  // namespace meander::control
