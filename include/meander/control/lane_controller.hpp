#pragma once
// The PI steering controller of paper §4.2 and the turn on the spot of §4.1.
//
//   v_l = v0 + K_P gamma + K_I s,   v_r = v0 - K_P gamma - K_I s,   s := s + gamma dt,
//
// with s reset at the start of each movement phase. The seed text garbles the sign of the
// I-term; it must act in the same direction as the P-term: with the paper's gains the closed
// loop (u' = v0 phi, phi' = -(2/b)(K_P gamma + K_I s), gamma ~ phi + u/L) then has the poles
// -0.27 and -0.51 +- 0.73i [1/s] — stable, and a robot 0.1 m off the lane converges without
// crossing it — while the opposite sign puts a pole at +0.42 (unstable). The test
// lane_controller_test checks the behaviour.

#include "meander/control/lane.hpp"
#include "meander/control/robot_interface.hpp"

namespace meander::control {

struct LaneControllerOptions {
  double v0 = 0.1;          // [m/s] lane speed (§4.2: 0.1 in simulation, 0.15 on the robot)
  double k_p = 0.2;         // [(m/s)/rad] proportional gain (§4.2)
  double k_i = 0.1;         // [(m/s)/(s rad)] integral gain (§4.2)
  double lookahead = 0.3;   // [m] sliding target distance L (§4.2: 0.3; robot: 1.0)
  double turn_speed = 0.1;  // [m/s] wheel speeds +-v in a turn on the spot (§4.1: 0.1)

  template <class V>
  void Visit(V& v) {
    v("v0", v0, 0.01, 1.0, "forward speed on lanes and lane switches [m/s] (paper §4.2: 0.1)");
    v("k_p", k_p, 0.0, 10.0, "PI steering proportional gain [(m/s)/rad] (§4.2: 0.2)");
    v("k_i", k_i, 0.0, 10.0, "PI steering integral gain [(m/s)/(s rad)] (§4.2: 0.1)");
    v("lookahead", lookahead, 0.01, 10.0, "sliding target distance L [m] (§4.2: 0.3)");
    v("turn_speed", turn_speed, 0.01, 1.0, "wheel speed in turns on the spot [m/s] (§4.1: 0.1)");
  }
};

// PI on the steering angle; one instance per movement phase (or Reset() at its start).
class SteeringController {
 public:
  explicit SteeringController(const LaneControllerOptions& options) : options_(options) {}

  void Reset() { integral_ = 0.0; }
  // Wheel speeds for steering angle gamma over one cycle dt; speed = forward speed v0.
  WheelCommand Command(double gamma, double dt);
  // Convenience: follow a lane / keep a heading from the current estimate.
  WheelCommand FollowLane(const Lane& lane, const Pose2& estimate, double dt) {
    return Command(LaneSteeringAngle(lane, estimate, options_.lookahead), dt);
  }
  WheelCommand FollowHeading(double heading, const Pose2& estimate, double dt) {
    return Command(HeadingSteeringAngle(heading, estimate), dt);
  }
  double integral() const { return integral_; }

 private:
  LaneControllerOptions options_;
  double integral_ = 0.0;
};

// One cycle of a turn on the spot toward `target_heading` from the estimate: wheel speeds
// -+turn_speed (left turn: left wheel backward), reduced in the last cycle so that the commanded
// rotation ends exactly on the target. Zero speeds once there. half_axle [m].
WheelCommand TurnOnSpot(double target_heading, const Pose2& estimate, double turn_speed,
                        double half_axle, double dt);

}  // namespace meander::control
