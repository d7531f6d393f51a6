#pragma once
// The robot's view of its own body (DESIGN.md §2): the narrow boundary between the robot side
// (control, meander, planner) and whatever moves the body — the simulator here, a real robot in
// principle. Everything that crosses it is sensor data with a timestamp or a wheel command; no
// true pose and no floor plan ever pass through.

#include "meander/core/sensor_data.hpp"
#include "meander/homing/homing_method.hpp"

namespace meander::control {

// Wheel speeds over ground [m/s], as the controller commands them (§4.2).
struct WheelCommand {
  double v_left = 0.0;
  double v_right = 0.0;
};

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  // Current (simulated) time [s] and the fixed control cycle Δt [s] (§5.2: 0.1 s).
  virtual SimTime Now() const = 0;
  virtual double CycleTime() const = 0;

  // Applies the command for one control cycle and advances the clock by Δt. Returns the
  // odometry of the cycle: the COMMANDED wheel distances v·Δt (§5.2: the filter's prediction
  // uses the commanded speeds), stamped with the time at the end of the cycle.
  virtual WheelOdometry Step(const WheelCommand& command) = 0;

  // True when the bumper fired during the last Step (the body hit something and stayed put).
  virtual bool Bumped() const = 0;

  // The range beams at the current time (§5.3).
  virtual RangeScan ReadRanges() = 0;

  // Captures a panoramic view now; each capture has a unique id. The image is present only when
  // the homing method in use needs images.
  virtual homing::View CaptureView() = 0;
};

}  // namespace meander::control
