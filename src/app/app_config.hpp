#pragma once
// The application's whole configuration: one options struct per module, each under its own
// YAML section. The app only wires modules together; the options and their defaults (the
// paper's values, § in the comments) live in the modules' headers.

#include <vector>

#include "meander/core/options.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/eval/ideal_coverage.hpp"
#include "meander/control/lane_controller.hpp"
#include "meander/homing/min_warp_options.hpp"
#include "meander/localization/particle_filter_options.hpp"
#include "meander/localization/wheel_calibration.hpp"
#include "meander/meander/meander_part_options.hpp"
#include "meander/planner/apartment_cleaner.hpp"
#include "meander/sim/noise_model_homing.hpp"
#include "meander/sim/simulated_robot.hpp"
#include "meander/topomap/landmark_selector.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "meander/world/range_sensor.hpp"

namespace meander::app {

struct AppConfig {
  // Add a module's options here and in Sections() below.
  RobotGeometry robot;
  homing::MinWarpOptions minwarp;
  world::RendererOptions renderer;
  world::RangeSensorOptions range;
  sim::SimulatedRobotOptions sim;               // wheel noise, cycle (§5.2)
  sim::NoiseModelHomingOptions homing_noise;    // §5.4
  localization::ParticleFilterOptions filter;   // §3
  localization::WheelCalibrationOptions wheel_calibration;  // learned wheel scale (clean runs)
  topomap::LandmarkSelectorOptions landmarks;   // §8.2
  control::LaneControllerOptions control;       // §4.2
  meander::MeanderPartOptions part;             // §4.1, §8.2
  occupancy::OccupancyMapOptions occupancy;     // range-sensor octree (§10.1)
  planner::TransitPlannerOptions transit;       // OMPL transit paths (§10.1)
  planner::PartCandidateOptions candidates;     // next-part candidates (§10.1)
  planner::AreaVsTransitOptions objective;      // their scoring
  planner::GainTrustOptions gain_trust;         // how far their predicted gains are trusted
  planner::PathFollowerOptions follower;        // transit path following
  planner::LeftoverSweepOptions sweep;          // sweeping up what the parts left
  planner::WallFollowerOptions wall_follower;   // the edge pass along the walls
  planner::RelocalizationOptions relocalization;  // finding the place again in the robot's own map
  planner::StartStretchOptions loop_closure;      // the edge pass recognising its start stretch
  planner::RoomSegmentationOptions rooms;         // rooms of the belief (cleaner.room_first, the coverage plan)
  planner::CoveragePlannerOptions coverage_plan;  // the whole floor as rooms, cells and a tour (cleaner.cell_tour)
  planner::ApartmentCleanerOptions cleaner;     // the whole-apartment run
  eval::IdealCoverageOptions ideal;             // `meander ideal`: the yardstick run on the true floor

  // The sections in a fixed order: the order of `meander config --dump`.
  std::vector<OptionSection> Sections() {
    std::vector<OptionSection> s;
    s.push_back(MakeOptionSection("robot", robot));
    s.push_back(MakeOptionSection("minwarp", minwarp));
    s.push_back(MakeOptionSection("renderer", renderer));
    s.push_back(MakeOptionSection("range", range));
    s.push_back(MakeOptionSection("sim", sim));
    s.push_back(MakeOptionSection("homing_noise", homing_noise));
    s.push_back(MakeOptionSection("filter", filter));
    s.push_back(MakeOptionSection("wheel_calibration", wheel_calibration));
    s.push_back(MakeOptionSection("landmarks", landmarks));
    s.push_back(MakeOptionSection("control", control));
    s.push_back(MakeOptionSection("part", part));
    s.push_back(MakeOptionSection("occupancy", occupancy));
    s.push_back(MakeOptionSection("transit", transit));
    s.push_back(MakeOptionSection("candidates", candidates));
    s.push_back(MakeOptionSection("objective", objective));
    s.push_back(MakeOptionSection("gain_trust", gain_trust));
    s.push_back(MakeOptionSection("follower", follower));
    s.push_back(MakeOptionSection("sweep", sweep));
    s.push_back(MakeOptionSection("wall_follower", wall_follower));
    s.push_back(MakeOptionSection("relocalization", relocalization));
    s.push_back(MakeOptionSection("loop_closure", loop_closure));
    s.push_back(MakeOptionSection("rooms", rooms));
    s.push_back(MakeOptionSection("coverage_plan", coverage_plan));
    s.push_back(MakeOptionSection("cleaner", cleaner));
    s.push_back(MakeOptionSection("ideal", ideal));
    return s;
  }
};

}  // namespace meander::app
