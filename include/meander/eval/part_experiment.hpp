#pragma once
// The paper's single-part experiment (§8.2–8.3) for one seed, and many seeds in parallel: a
// SimulatedRobot in a floor plan (world side), a MeanderPart with its own ParticleFilter and
// TopoMetricMap (robot side), the homing method behind homing::HomingMethod, and the lane
// measures (§7) from the true poses of the map nodes' captures. This file is where the two sides
// meet; the robot side gets only the RobotInterface, the views and the homing results.
//
// Every run draws from its own streams of its own seed (wheel noise, range noise, homing noise,
// filter), so a run's result depends on its seed only — not on which thread ran it or when.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "meander/control/lane_controller.hpp"
#include "meander/core/pose2.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/eval/lane_measures.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_cloud.hpp"
#include "meander/localization/particle_filter_options.hpp"
#include "meander/meander/meander_part.hpp"
#include "meander/sim/capture_log.hpp"
#include "meander/sim/noise_model_homing.hpp"
#include "meander/sim/simulated_robot.hpp"
#include "meander/topomap/landmark_selector.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::eval {

struct PartExperimentConfig {
  RobotGeometry robot;
  sim::SimulatedRobotOptions sim;
  world::RangeSensorOptions range;
  localization::ParticleFilterOptions filter;
  topomap::LandmarkSelectorOptions landmarks;
  control::LaneControllerOptions controller;
  meander::MeanderPartOptions part;
  meander::PartSpec spec;  // lane_angle is taken from `start`
  Pose2 start;             // the dock: true start pose, known to the robot (§3.1)
  bool keep_clouds = true; // keep the node clouds in the result (pictures); off for sweeps
  bool keep_spread = false; // record the cloud's spread after every cycle (Fig. 15); off for sweeps
};

// Makes the homing method of one run. The capture log is the run's world-side truth (the noise
// model needs it; min-warping ignores it); seed is the run's seed.
using HomingFactory =
    std::function<std::unique_ptr<homing::HomingMethod>(const sim::CaptureLog& log, uint64_t seed)>;

// The paper's homing noise model (§5.4) as a factory.
HomingFactory NoiseModelHomingFactory(const sim::NoiseModelHomingOptions& options);

struct NodeRecord {
  int lane = 0;
  Pose2 truth;     // true pose at the capture (world side)
  Pose2 estimate;  // the node's cloud estimate (robot side)
  localization::ParticleCloud cloud;  // empty unless keep_clouds
};

// The particle cloud's position spread after one control cycle (= one prediction step), as in
// the paper's Fig. 15: the (x, y) covariance of all particles (§8.3), and the area of its
// 1-sigma ellipse, pi * sqrt(det).
struct CloudSpread {
  int step = 0;       // control cycle (prediction step), from 1
  int lane = 0;       // the part's current lane index
  bool node = false;  // a map node was stored in this cycle
  double var_x = 0.0, var_y = 0.0, cov_xy = 0.0;  // [m²]
  double area = 0.0;  // [m²]
};

struct PartRunResult {
  uint64_t seed = 0;
  LaneMeasures measures;
  std::vector<NodeRecord> nodes;
  std::vector<Pose2> true_path;       // every cycle
  std::vector<Pose2> estimated_path;  // every cycle
  std::vector<CloudSpread> spread;    // every cycle, when keep_spread
  int lanes = 0;
  int cycles = 0;
  int collisions = 0;
  int homing_calls = 0;
  std::string end_reason;
};

// One run. renderer: required when the homing method needs images (else may be null); it is
// shared read-only between runs. on_cycle (may be empty) sees the part's progress every cycle.
PartRunResult RunPartExperiment(const world::FloorPlan& plan, const PartExperimentConfig& config,
                                uint64_t seed, const HomingFactory& homing,
                                const world::PanoramicRenderer* renderer,
                                const std::function<void(const meander::PartProgress&)>& on_cycle = {});

// Runs the seeds on `threads` worker threads (0 = all cores); results in the order of `seeds`.
// on_done(k) is called (serialised) after each finished run with the number finished so far.
std::vector<PartRunResult> RunPartExperiments(const world::FloorPlan& plan,
                                              const PartExperimentConfig& config,
                                              const std::vector<uint64_t>& seeds,
                                              const HomingFactory& homing,
                                              const world::PanoramicRenderer* renderer, int threads,
                                              const std::function<void(int)>& on_done = {});

// A batch of independent jobs on worker threads (each job writes only its own slot): the same
// results whatever the thread count. Exceptions are rethrown (the first, by job order).
void ParallelFor(int jobs, int threads, const std::function<void(int)>& job,
                 const std::function<void(int)>& on_done = {});

}  // namespace meander::eval
