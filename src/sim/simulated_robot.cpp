#include "meander/sim/simulated_robot.hpp"

#include <memory>
#include <utility>

#include "meander/sim/collision.hpp"
#include "meander/sim/diff_drive.hpp"

namespace meander::sim {

SimulatedRobot::SimulatedRobot(const world::FloorPlan& plan, const RobotGeometry& geometry,
                               const SimulatedRobotOptions& options, const Pose2& true_start,
                               uint64_t seed, RangeSensor range_sensor, Camera camera)
    : plan_(plan),
      geometry_(geometry),
      options_(options),
      pose_(true_start),
      wheel_rng_(Rng::ForPurpose(seed, "wheel_noise")),
      range_rng_(Rng::ForPurpose(seed, "range_noise")),
      range_sensor_(std::move(range_sensor)),
      camera_(std::move(camera)) {
  path_.push_back(pose_);
}

WheelOdometry SimulatedRobot::Step(const control::WheelCommand& command) {
  const double dt = options_.cycle_time;
  const control::WheelCommand real = RealWheelSpeeds(command, options_.noise, wheel_rng_);
  const Pose2 next = IntegrateArc(pose_, real.v_left * dt, real.v_right * dt, geometry_.axle());
  // The body stops at the obstacle instead of passing through it.
  bumped_ = DiskCollides(plan_, next.position(), geometry_.radius(), geometry_.height);
  if (bumped_) {
    ++collisions_;
  } else {
    pose_ = next;
  }
  now_ += dt;
  path_.push_back(pose_);
  // The robot side is told what it commanded (§5.2), not what happened. A bumper contact stops
  // the motors before the body moves into the obstacle: the command became zero, and so is the
  // odometry of that cycle (the robot knows it was stopped: Bumped()).
  if (bumped_) return {now_, 0.0, 0.0};
  return {now_, command.v_left * dt, command.v_right * dt};
}

RangeScan SimulatedRobot::ReadRanges() {
  RangeScan scan;
  if (range_sensor_) scan = range_sensor_(pose_, range_rng_);
  scan.stamp = now_;
  return scan;
}

homing::View SimulatedRobot::CaptureView() {
  homing::View view;
  view.capture_id = captures_.Add(now_, pose_);
  view.stamp = now_;
  if (camera_) view.image = std::make_shared<const Panorama>(camera_(pose_));
  return view;
}

}  // namespace meander::sim
