#include "meander/eval/coverage_run.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <nlohmann/json.hpp>

#include "meander/localization/particle_filter.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::eval {

CleaningRunResult RunCleaning(const world::FloorPlan& plan, const CleaningRunConfig& config, uint64_t seed,
                              const HomingFactory& make_homing, const world::PanoramicRenderer* renderer,
                              const std::function<void(const planner::CleanerStatus&, double)>& progress,
                              const std::function<void(const planner::DecisionSnapshot&)>& on_decision,
                              const std::function<void(const RunFrame&)>& on_frame, double frame_interval) {
  const auto t0 = std::chrono::steady_clock::now();
  CleaningRunResult r;
  r.seed = seed;
  // --- world side ---
  const world::RangeSensorOptions range = config.range;
  sim::SimulatedRobot robot(
      plan, config.cleaner.robot, config.sim, config.dock, seed,
      [&plan, range](const Pose2& pose, Rng& rng) { return world::SimulateRangeScan(plan, pose, range, rng); },
      nullptr);
  // The robot side calls the method through the audit, which alone reads the true capture poses.
  auto audited = std::make_unique<AuditedHoming>(make_homing(robot.captures(), seed), robot.captures());
  AuditedHoming& audit = *audited;
  std::unique_ptr<homing::HomingMethod> homing = std::move(audited);
  if (homing->NeedsImages() && !renderer) throw std::invalid_argument("RunCleaning: the homing method needs a renderer");
  // Images also for the edge pass's loop closure, whatever the homing method.
  if (renderer && (homing->NeedsImages() || config.cleaner.cleaner.edge_loop_closure))
    robot.SetCamera([renderer](const Pose2& pose) { return renderer->Render(pose); });
  r.floor = ComputeCleanableFloor(plan, config.dock, config.coverage);
  const occupancy::GridGeometry g = r.floor.geometry;
  r.true_cleaned = std::make_unique<occupancy::PortCoverage>(g, config.coverage.port_width);
  r.belief_cleaned = std::make_unique<occupancy::PortCoverage>(g, config.coverage.port_width);
  r.true_cleaned->AddPose(config.dock);

  // --- robot side: it knows its start pose (the dock, §3.1) and nothing else of the world ---
  localization::ParticleFilterOptions filter_options = config.filter;
  if (filter_options.homing_outlier < 0.0)
    filter_options.homing_outlier = std::max(homing->OutlierRate(), config.cleaner.cleaner.homing_outlier_floor);
  localization::ParticleFilter filter(filter_options, config.cleaner.robot, config.dock,
                                      Rng::ForPurpose(seed, "particle_filter"));
  topomap::TopoMetricMap map;
  topomap::LandmarkSelector landmarks(config.landmarks);
  planner::ApartmentCleaner cleaner(config.cleaner, robot, filter, map, landmarks, *homing, seed);
  cleaner.SetDecisionObserver(on_decision);

  // --- the truth, recorded cycle by cycle (world side) ---
  size_t seen = 1;  // true_path()[0] is the start
  int current_mode_part = -2;
  double coverage_so_far = 0.0;
  int cycles = 0;
  int frames = 0;
  double next_frame = 0.0;
  double next_sample = 0.0;
  auto record = [&](const planner::CleanerStatus& s) {
    const auto& path = robot.true_path();
    const int mode_part = s.mode == planner::CleanerMode::kPart    ? s.part
                          : s.mode == planner::CleanerMode::kSweep ? kSweepStretch
                          : s.mode == planner::CleanerMode::kEdge  ? kEdgeStretch
                                                                   : kTransitStretch;
    double* transit_length = nullptr;  // of this transit's purpose
    if (s.mode == planner::CleanerMode::kTransit || s.mode == planner::CleanerMode::kReturn)
      transit_length = &r.transit_by_purpose_m[s.mode == planner::CleanerMode::kReturn ? "home" : ToString(s.transit)];
    for (; seen < path.size(); ++seen) {
      if (transit_length) *transit_length += path[seen].DistanceTo(path[seen - 1]);
      if (mode_part != current_mode_part || r.true_path.empty()) {
        r.true_path.push_back({mode_part, {path[seen - 1]}});
        current_mode_part = mode_part;
      }
      r.true_path.back().poses.push_back(path[seen]);
      r.true_cleaned->AddPose(path[seen]);
    }
    if (s.time >= next_sample) {
      r.localization.push_back({s.time, mode_part, robot.true_pose(), filter.Estimate()});
      next_sample += kLocalizationSampleInterval;
    }
    if (on_frame && (s.time >= next_frame || s.mode == planner::CleanerMode::kDone)) {
      RunFrame f;
      f.index = frames++;
      f.status = s;
      f.floor = &r.floor;
      f.cleaned = r.true_cleaned.get();
      f.path = &r.true_path;
      on_frame(f);
      next_frame = s.mode == planner::CleanerMode::kDone ? std::numeric_limits<double>::infinity()
                                                         : next_frame + frame_interval;
    }
    if (!progress) return;
    // The coverage shown while running is recounted every 20 s of simulated time (a full count
    // visits every cell).
    if (++cycles % 200 == 0 && r.floor.cleanable_cells) {
      size_t hits = 0;
      const auto& passes = r.true_cleaned->passes();
      for (size_t i = 0; i < passes.size(); ++i) hits += passes[i] && r.floor.cleanable[i];
      coverage_so_far = double(hits) / double(r.floor.cleanable_cells);
    }
    progress(s, coverage_so_far);
  };
  cleaner.Run(record);

  // --- evaluation ---
  r.truth = EvaluateCoverage(r.floor, *r.true_cleaned);
  r.estimated_path = cleaner.estimated_path();
  for (const Pose2& p : r.estimated_path) r.belief_cleaned->AddPose(p);
  r.belief = EvaluateCoverage(r.floor, *r.belief_cleaned);
  r.belief_grid = cleaner.BeliefGrid();
  r.occupancy_bt = cleaner.occupancy().EncodeBinary();
  r.parts = cleaner.parts();
  r.decisions = cleaner.decisions();
  const auto& path = robot.true_path();
  for (const PathStretch& s : r.true_path) {
    double len = 0.0;
    for (size_t i = 1; i < s.poses.size(); ++i) len += s.poses[i].DistanceTo(s.poses[i - 1]);
    r.path_length_m += len;
    if (s.part == kTransitStretch) r.transit_length_m += len;
  }
  // Turns on the spot: maximal runs of cycles that rotate without moving, summing > 45 degrees.
  double run = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double dth = std::abs(AngleDiff(path[i].theta, path[i - 1].theta));
    r.turn_angle_rad += dth;
    // A lane cycle moves 0.01 m; a turn on the spot moves only by the wheel noise.
    const bool on_spot = path[i].DistanceTo(path[i - 1]) < 0.004 && dth > 1e-3;
    if (on_spot) {
      run += dth;
    } else {
      if (run > DegToRad(45.0)) ++r.turns;
      run = 0.0;
    }
  }
  if (run > DegToRad(45.0)) ++r.turns;
  r.by_motion = CoverageByMotion(r.floor, r.true_path, config.coverage.port_width);
  r.without_transit = CoverageWithoutTransit(r.floor, r.true_path, config.coverage.port_width);
  r.repeat_causes = AttributeRepeats(r.floor, *r.true_cleaned, r.true_path, config.coverage.port_width);
  r.sim_time_s = robot.Now();
  r.collisions = robot.collisions();
  r.returned_home = cleaner.returned_home();
  r.return_end = cleaner.return_end();
  r.edge_pass = cleaner.edge_pass();
  r.sweeps = cleaner.sweeps();
  r.relocalizations = cleaner.relocalization_records();
  r.first_plan = cleaner.first_plan();
  r.plans = cleaner.plan_records();
  r.stages = cleaner.stages();
  r.dock_error_m = robot.true_pose().DistanceTo(config.dock);
  r.final_position_error_m = filter.Estimate().DistanceTo(robot.true_pose());
  r.final_heading_error_rad = AngleDiff(filter.Estimate().theta, robot.true_pose().theta);
  r.wheel_scale = filter.wheel_scale();
  r.homing_gated = filter.homing_gated();
  r.homing_outlier = filter_options.homing_outlier;
  r.homing_releases = filter.homing_releases();
  r.homing_audit = audit.records();
  r.nodes = map.size();
  nlohmann::json nodes = nlohmann::json::array();
  std::vector<std::pair<Pose2, Pose2>> node_poses, wall_node_poses;
  for (const topomap::MapNode& n : map.nodes()) {
    const Pose2 t = robot.captures().Get(n.view.capture_id).true_pose;
    node_poses.push_back({n.estimate, t});
    if (n.part_id == planner::kWallTrailPart) wall_node_poses.push_back({n.estimate, t});
    nodes.push_back({{"id", n.id},
                     {"part", n.part_id},
                     {"lane", n.lane_id},
                     {"index", n.index_on_lane},
                     {"estimate", {n.estimate.x, n.estimate.y, n.estimate.theta}},
                     {"truth", {t.x, t.y, t.theta}},
                     {"stamp", n.stamp}});
  }
  r.node_error = SummarizeMapNodeErrors(node_poses);
  r.wall_node_error = SummarizeMapNodeErrors(wall_node_poses);
  MapErrorOptions map_error;
  map_error.body_height = config.cleaner.robot.height;
  r.map_error = EvaluateMapError(plan, r.floor, r.belief_grid, map_error);
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : r.parts)
    parts.push_back({{"id", p.part_id},
                     {"parent", p.parent},
                     {"border", p.border},
                     {"end", p.end},
                     {"lanes", p.lanes},
                     {"nodes", p.nodes},
                     {"predicted_gain_m2", p.predicted_gain_m2},
                     {"belief_gain_m2", p.belief_gain_m2},
                     {"gain_trust", p.gain_trust}});
  r.topomap_json = nlohmann::json{{"nodes", nodes}, {"parts", parts}}.dump(1) + "\n";
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace meander::eval
