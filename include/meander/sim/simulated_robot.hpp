#pragma once
// The simulated robot: the TRUE body in the true world (paper §5). It keeps the truth inside —
// the true pose, the true path, the capture log, the collision count — and offers the robot side
// only the narrow control::RobotInterface: commanded odometry, range scans, views, the bumper.
//
// Each control cycle (Δt = 0.1 s, §5.2) the commanded wheel speeds are turned into real ones by
// the noise model of eqs. (8, 9) and the true pose is moved along the exact arc. A move whose end
// pose would overlap the world (robot disk vs cells that block below the body's height) is not
// made: the robot stays where it was, the bumper fires and the collision is counted. The body
// never passes through anything.

#include <functional>
#include <utility>
#include <vector>

#include "meander/control/robot_interface.hpp"
#include "meander/core/panorama.hpp"
#include "meander/core/pose2.hpp"
#include "meander/core/random.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/sim/capture_log.hpp"
#include "meander/sim/wheel_noise.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::sim {

struct SimulatedRobotOptions {
  double cycle_time = 0.1;  // [s] control cycle Δt (paper §5.2, §6.1: 0.1 s)
  WheelNoiseOptions noise;  // eqs. (8, 9)

  template <class V>
  void Visit(V& v) {
    v("cycle_time", cycle_time, 0.01, 1.0, "control cycle [s] (paper §5.2: 0.1)");
    noise.Visit(v);
  }
};

class SimulatedRobot final : public control::RobotInterface {
 public:
  // Range beams for a true pose (the world's ray caster plus sensor noise); the stamp is set here.
  using RangeSensor = std::function<RangeScan(const Pose2& true_pose, Rng& rng)>;
  // A panoramic image for a true pose (the world's renderer); empty when views need no image.
  using Camera = std::function<Panorama(const Pose2& true_pose)>;

  // plan must outlive the robot. seed drives the wheel noise ("wheel_noise") and the range
  // sensor noise ("range_noise") streams.
  SimulatedRobot(const world::FloorPlan& plan, const RobotGeometry& geometry,
                 const SimulatedRobotOptions& options, const Pose2& true_start, uint64_t seed,
                 RangeSensor range_sensor, Camera camera);
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  // --- robot side (control::RobotInterface) ---
  SimTime Now() const override { return now_; }
  double CycleTime() const override { return options_.cycle_time; }
  WheelOdometry Step(const control::WheelCommand& command) override;
  bool Bumped() const override { return bumped_; }
  RangeScan ReadRanges() override;
  homing::View CaptureView() override;

  // --- world side only (the app and the evaluation; never handed to the robot side) ---
  // Installs the camera's renderer (e.g. once it is known that the homing method needs images).
  void SetCamera(Camera camera) { camera_ = std::move(camera); }
  const Pose2& true_pose() const { return pose_; }
  // The true pose after every cycle, starting with the start pose.
  const std::vector<Pose2>& true_path() const { return path_; }
  const CaptureLog& captures() const { return captures_; }
  int collisions() const { return collisions_; }

 private:
  const world::FloorPlan& plan_;
  RobotGeometry geometry_;
  SimulatedRobotOptions options_;
  Pose2 pose_;
  SimTime now_ = 0.0;
  Rng wheel_rng_, range_rng_;
  RangeSensor range_sensor_;
  Camera camera_;
  CaptureLog captures_;
  std::vector<Pose2> path_;
  int collisions_ = 0;
  bool bumped_ = false;
};

}  // namespace meander::sim
