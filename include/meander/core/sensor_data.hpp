#pragma once
// Sensor data as the robot side receives it (DESIGN.md §2: the robot never reads the truth).
// Every message carries the simulated time at which it was measured.

#include <vector>

namespace meander {

using SimTime = double;  // [s] simulated time since the start of a run

// Wheel odometry of one control cycle: distances the wheel encoders report [m].
struct WheelOdometry {
  SimTime stamp = 0.0;
  double ds_left = 0.0;   // [m]
  double ds_right = 0.0;  // [m]
};

// One range beam: bearing in the robot frame, measured distance, whether anything was hit
// within the sensor's maximum range (a miss reports no distance).
struct RangeReading {
  double bearing = 0.0;  // [rad] counter-clockwise from the robot heading
  double range = 0.0;    // [m] from the robot centre, valid only when hit
  bool hit = false;
};

struct RangeScan {
  SimTime stamp = 0.0;
  std::vector<RangeReading> readings;
};

}  // namespace meander
