#pragma once
// The robot's body, known to both sides (the robot knows its own shape): paper §5.1.

namespace meander {

struct RobotGeometry {
  double diameter = 0.33;         // [m] round body (§5.1)
  double height = 0.10;           // [m] top of the body; it passes under anything higher (§5.1)
  double wheel_diameter = 0.078;  // [m] (§5.1)
  double half_axle = 0.1545;      // [m] wheel distance from the centre (§5.1)
  double camera_height = 0.10;    // [m] panoramic camera above the floor (§5.3)

  double radius() const { return 0.5 * diameter; }
  double axle() const { return 2.0 * half_axle; }

  template <class V>
  void Visit(V& v) {
    v("diameter", diameter, 0.05, 2.0, "robot body diameter [m] (paper §5.1: 0.33)");
    v("height", height, 0.01, 1.0, "robot body height [m] (§5.1: 0.1)");
    v("wheel_diameter", wheel_diameter, 0.01, 0.5, "wheel diameter [m] (§5.1: 0.078)");
    v("half_axle", half_axle, 0.02, 1.0, "wheel distance from the centre [m] (§5.1: 0.1545)");
    v("camera_height", camera_height, 0.02, 2.0, "panoramic camera height [m] (§5.3: 0.1)");
  }
};

}  // namespace meander
