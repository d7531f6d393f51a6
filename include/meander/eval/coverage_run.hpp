#pragma once
// A whole-apartment cleaning run for one seed (issue 5): the simulated robot in the floor plan
// (world side) driven by the robot-side upper layer (planner::ApartmentCleaner), and the coverage
// accounting of DESIGN.md §5 from the TRUE poses (and, separately, from the estimated ones). This
// file is where the two sides meet; the robot side gets only the RobotInterface.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "meander/eval/coverage.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/eval/homing_audit.hpp"
#include "meander/eval/localization_trace.hpp"
#include "meander/eval/map_error.hpp"
#include "meander/eval/map_node_error.hpp"
#include "meander/eval/motion_breakdown.hpp"
#include "meander/eval/part_experiment.hpp"
#include "meander/eval/repeat_causes.hpp"
#include "meander/occupancy/grid_2d.hpp"
#include "meander/planner/apartment_cleaner.hpp"
#include "meander/sim/simulated_robot.hpp"
#include "meander/topomap/landmark_selector.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::eval {

struct CleaningRunConfig {
  planner::ApartmentCleanerConfig cleaner;  // robot side
  sim::SimulatedRobotOptions sim;           // world side
  world::RangeSensorOptions range;
  localization::ParticleFilterOptions filter;
  topomap::LandmarkSelectorOptions landmarks;
  CoverageOptions coverage;
  Pose2 dock;                               // true start = the robot's known start (§3.1)
};

// [s] simulated time between the samples of CleaningRunResult::localization.
constexpr double kLocalizationSampleInterval = 1.0;

struct CleaningRunResult {
  uint64_t seed = 0;
  CleanableFloor floor;
  CoverageReport truth;                     // from the true poses
  CoverageReport belief;                    // from the estimated poses, against the same floor
  std::unique_ptr<occupancy::PortCoverage> true_cleaned;
  std::unique_ptr<occupancy::PortCoverage> belief_cleaned;
  std::vector<PathStretch> true_path;       // by mode: part k or transit (-1)
  std::vector<Pose2> estimated_path;
  std::vector<LocalizationSample> localization;  // estimate vs truth every kLocalizationSampleInterval
  std::vector<HomingAuditRecord> homing_audit;   // every homing result against the true capture poses
  occupancy::OccupancyGrid2D belief_grid;   // the robot's own 2-D occupancy at the end
  std::string occupancy_bt;                 // the octree, OctoMap binary
  std::vector<planner::PartRecord> parts;
  std::vector<planner::DecisionRecord> decisions;
  double path_length_m = 0.0;               // true
  double transit_length_m = 0.0;            // true, transit and return
  std::vector<MotionShare> by_motion;       // the path by motion, and what each cleaned alone
  CoverageReport without_transit;           // coverage as if the port were off on transits
  RepeatBreakdown repeat_causes;            // every repeated cell by what made it repeated
  // [m] true transit path by what it was for (planner::TransitPurpose names; "home": the way back)
  std::map<std::string, double> transit_by_purpose_m;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double dock_error_m = 0.0;                // true final position vs the dock
  double final_position_error_m = 0.0;      // the robot's final estimate vs its true position
  double final_heading_error_rad = 0.0;     // the same for the heading (estimate − truth, wrapped)
  double wheel_scale = 0.0;                 // the differential wheel scale the filter learned (robot side)
  int64_t homing_gated = 0;                 // homing measurements the filter's compass gate kept out
  int64_t homing_releases = 0;              // times the filter widened its cloud (homing_unexplained_release)
  double homing_outlier = 0.0;              // ε the filter used: the share of homing results it took as outliers
  bool returned_home = false;
  std::string return_end;                   // how the way home ended (ApartmentCleaner::return_end)
  planner::EdgePassRecord edge_pass;        // robot side: how the edge pass went
  planner::SweepRecord sweeps;              // robot side: how the final sweeps went
  std::vector<planner::RelocalizationRecord> relocalizations;  // robot side: whole-map place searches on the way
  std::optional<planner::CoveragePlan> first_plan;  // robot side: the cell tour's first coverage plan
  std::vector<planner::PlanRecord> plans;           // robot side: it and every replan
  std::vector<planner::StageRecord> stages;         // robot side: the mission's stages in order
  int collisions = 0;
  int turns = 0;                            // turns on the spot (true path, heading change > 45° without moving)
  double turn_angle_rad = 0.0;              // total |heading change| of the true path
  int nodes = 0;
  // The map nodes' final estimates against their views' true poses: all, and those of the wall
  // loops (planner::kWallTrailPart: the edge pass's nodes).
  MapNodeErrorSummary node_error, wall_node_error;
  MapErrorReport map_error;                 // the robot's occupancy map against the plan (eval/map_error)
  std::string topomap_json;                 // nodes with estimate, truth, part, lane
};

// The run so far, world side (for an image sequence of the run). Pointers valid during the call.
struct RunFrame {
  int index = 0;
  planner::CleanerStatus status;
  const CleanableFloor* floor = nullptr;
  const occupancy::PortCoverage* cleaned = nullptr;  // by the true poses
  const std::vector<PathStretch>* path = nullptr;    // the true path so far
};

// progress: (status, coverage of the cleanable floor so far by the truth) every cycle.
// on_frame: every frame_interval [s] of simulated time (and at the end), when given.
CleaningRunResult RunCleaning(const world::FloorPlan& plan, const CleaningRunConfig& config, uint64_t seed,
                              const HomingFactory& homing, const world::PanoramicRenderer* renderer,
                              const std::function<void(const planner::CleanerStatus&, double)>& progress = {},
                              const std::function<void(const planner::DecisionSnapshot&)>& on_decision = {},
                              const std::function<void(const RunFrame&)>& on_frame = {}, double frame_interval = 60.0);

}  // namespace meander::eval
