// `meander clean PLAN --out DIR`: the whole-apartment cleaning run (issue 5, paper §10.1): meander
// parts one after another, placed by the robot's own planner on its own maps, OMPL transit paths
// between them, and home to the dock. Writes the coverage picture and map, the robot's maps, a
// summary and metrics.

#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/core/error.hpp"
#include "meander/core/progress.hpp"
#include "meander/eval/coverage_run.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/occupancy/ros_map_writer.hpp"
#include "dock_argument.hpp"
#include "fixed_format.hpp"
#include "part_outputs.hpp"
#include "plan_argument.hpp"
#include "planner_preset.hpp"

namespace meander::app {
namespace {

struct CleanFlags {
  std::string homing = "noise";
  std::string localization = "filter";
  std::string dock;  // "x,y,theta"
  std::string decisions;  // folder for one picture per planner decision
  double px_per_metre = 0.0;  // picture scale; 0 = the plan drawing's default (about 400 px across)
  std::string frames;         // folder for an image sequence of the run
  double frame_interval = 60.0;  // [s] simulated time between frames
  bool homing_csv = false;       // write homing.csv (every homing result against the truth)
  std::string planner = "adjoining";  // planner_preset.hpp
};

// The robot's whole-map place searches: when, what set them off, what they found.
nlohmann::json StagesJson(const std::vector<planner::StageRecord>& stages) {
  nlohmann::json out = nlohmann::json::array();
  for (const planner::StageRecord& s : stages)
    out.push_back({{"stage", planner::ToString(s.stage)}, {"outcome", planner::ToString(s.outcome)}, {"start_s", s.start_s},
                   {"end_s", s.end_s}, {"path_m", s.path_m}, {"parts", s.parts}, {"cleaned_m2", s.cleaned_m2}});
  return out;
}

nlohmann::json NodeErrorJson(const eval::MapNodeErrorSummary& e) {
  return {{"nodes", e.nodes},         {"mean_m", e.mean_m},       {"p95_m", e.p95_m},
          {"max_m", e.max_m},         {"far_share", e.far_share}, {"heading_p95_rad", e.heading_p95_rad}};
}

nlohmann::json RelocalizationJson(const std::vector<planner::RelocalizationRecord>& records) {
  nlohmann::json out = nlohmann::json::array();
  for (const planner::RelocalizationRecord& r : records) {
    nlohmann::json j = {{"time_s", r.time_s},
                        {"valid_share", r.valid_share},
                        {"best_node", r.decision.best_node},
                        {"best_ratio", r.decision.best_ratio},
                        {"best_local_ratio", r.decision.best_local_ratio},
                        {"jump_m", r.decision.jump_m},
                        {"moved", r.decision.pose.has_value()}};
    if (r.decision.pose) j["pose"] = {r.decision.pose->x, r.decision.pose->y, r.decision.pose->theta};
    out.push_back(j);
  }
  return out;
}

// The first coverage plan (rooms, cells with their lanes, the tour) and every plan's record.
nlohmann::json PlanJson(const planner::CoveragePlan& plan, const std::vector<planner::PlanRecord>& records) {
  nlohmann::json rooms = nlohmann::json::array(), cells = nlohmann::json::array(), tour = nlohmann::json::array();
  for (const planner::PlannedRoom& r : plan.rooms)
    rooms.push_back({{"direction_rad", r.direction}, {"own_walls", r.own_walls}, {"area_m2", r.area_m2}, {"open_m2", r.open_m2}});
  for (const planner::PlannedCell& c : plan.cells) {
    nlohmann::json lanes = nlohmann::json::array();
    for (const planner::SweepLane& l : c.cell.lanes) lanes.push_back({l.a.x(), l.a.y(), l.b.x(), l.b.y()});
    cells.push_back({{"room", c.room}, {"lanes", lanes}});
  }
  for (const planner::PlannedStep& st : plan.tour)
    tour.push_back({{"cell", st.cell}, {"corner", st.corner}, {"adjoins_map", st.adjoins_map}});
  nlohmann::json plans = nlohmann::json::array();
  for (const planner::PlanRecord& p : records)
    plans.push_back({{"time_s", p.time},
                     {"rooms", p.rooms},
                     {"cells", p.cells},
                     {"unreachable_cells", p.unreachable_cells},
                     {"unadjoined_steps", p.unadjoined_steps},
                     {"open_m2", p.open_m2},
                     {"tour_length_m", p.tour_length_m},
                     {"lane_length_m", p.lane_length_m},
                     {"steps_done", p.steps_done},
                     {"steps_skipped", p.steps_skipped},
                     {"deviation", planner::ToString(p.deviation)}});
  return {{"first_plan",
           {{"rooms", rooms}, {"cells", cells}, {"tour", tour}, {"tour_length_m", plan.tour_length_m},
            {"lane_length_m", plan.lane_length_m}, {"unreachable_cells", plan.unreachable_cells}}},
          {"plans", plans}};
}

}  // namespace

void RegisterCleanCommand(CLI::App& app) {
  auto plan_arg = std::make_shared<PlanArgument>();
  auto flags = std::make_shared<CommonFlags>();
  auto clean = std::make_shared<CleanFlags>();
  CLI::App* cmd = app.add_subcommand(
      "clean", "Clean a whole apartment: adjoining meander parts, OMPL transit paths, coverage maps (paper §10.1)");
  AddPlanArgument(cmd, *plan_arg);
  AddOutFlag(cmd, *flags, true, "Output folder");
  AddSeedFlag(cmd, *flags);
  AddConfigFlags(cmd, *flags);
  cmd->add_option("--homing", clean->homing, "Homing method: minwarp (rendered views, §2) or noise (§5.4 model)")
      ->capture_default_str();
  cmd->add_option("--localization", clean->localization,
                  "filter (particle filter, §3) or perfect (noise-free odometry, no corrections: the planner's "
                  "share of missed floor)")
      ->capture_default_str();
  cmd->add_option("--dock", clean->dock, "Start pose x,y,theta (default: the plan's dock, else one chosen)");
  cmd->add_option("--decisions", clean->decisions,
                  "Write one picture per planner decision (belief, candidates, the choice) into this folder");
  cmd->add_option("--frames", clean->frames,
                  "Write an image sequence of the run into this folder (frame_00000.png, ...: the coverage picture "
                  "so far)");
  cmd->add_option("--frame-interval", clean->frame_interval, "Simulated seconds between frames")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_flag("--homing-csv", clean->homing_csv,
               "Also write homing.csv: every homing result with the true home angle and compass (several MB)");
  cmd->add_option("--px-per-metre", clean->px_per_metre,
                  "Scale of the pictures in pixels per metre (0 = default, about 400 px across; max 400)")
      ->check(CLI::Range(0.0, 400.0));
  cmd->add_option("--planner", clean->planner,
                  "adjoining (the paper's greedy adjoining parts, §10.1) or planned (rooms, cells and a tour on the "
                  "robot's map: configs/planned.yaml)")
      ->capture_default_str()
      ->check(CLI::IsMember({"adjoining", "planned"}));
  cmd->callback([plan_arg, flags, clean]() {
    CommonFlags with_preset = *flags;
    if (clean->planner == "planned")
      with_preset.sets.insert(with_preset.sets.begin(), PlannedPreset().begin(), PlannedPreset().end());
    AppConfig config = LoadAppConfig(with_preset);
    if (clean->localization != "filter" && clean->localization != "perfect")
      throw InputError("command line", "--localization",
                       "'" + clean->localization + "' is not a localization mode; allowed: filter, perfect");
    const eval::HomingFactory homing = MakeHomingFactory(clean->homing, config);
    const world::FloorPlan plan = LoadPlanArgument(*plan_arg);

    eval::CleaningRunConfig c;
    c.cleaner.robot = config.robot;
    c.cleaner.part = config.part;
    c.cleaner.controller = config.control;
    c.cleaner.occupancy = config.occupancy;
    c.cleaner.transit = config.transit;
    c.cleaner.candidates = config.candidates;
    c.cleaner.objective = config.objective;
    c.cleaner.gain_trust = config.gain_trust;
    c.cleaner.follower = config.follower;
    c.cleaner.sweep = config.sweep;
    c.cleaner.wall_follower = config.wall_follower;
    c.cleaner.relocalization = config.relocalization;
    c.cleaner.loop_closure = config.loop_closure;
    c.cleaner.rooms = config.rooms;
    c.cleaner.coverage_plan = config.coverage_plan;
    c.cleaner.wheel_calibration = config.wheel_calibration;
    c.cleaner.cleaner = config.cleaner;
    c.sim = config.sim;
    c.range = config.range;
    c.filter = config.filter;
    c.landmarks = config.landmarks;
    c.coverage.port_width = config.cleaner.port_width;
    c.coverage.robot_radius = config.robot.radius();
    c.coverage.robot_height = config.robot.height;
    c.cleaner.occupancy.max_range = config.range.max_range;
    if (clean->localization == "perfect") {
      // The wheels move exactly as commanded and the filter predicts without spread: the estimate
      // IS the true pose, and the robot side still never reads it.
      c.sim.noise.eta_left = c.sim.noise.eta_right = c.sim.noise.epsilon = 0.0;
      c.filter.k_odo = c.filter.k_odo_first_lane = 0.0;
      // The edge pass's own k_odo too (configs/edge_pass_first.yaml sets 0.0005): a spread cloud
      // with no corrections to draw it in has a mean that wanders off the body (studio, seed 1:
      // 0.6 m after the 32 m pass).
      c.cleaner.cleaner.edge_k_odo = 0.0;
      c.cleaner.part.corrections = false;
      c.cleaner.cleaner.corrections = false;
    }
    const DockChoice dock = ResolveDock(clean->dock, plan, c.coverage);
    c.dock = dock.pose;
    const std::string& dock_source = dock.source;
    // The edge pass's loop closure compares views whatever the homing method (a camera is on
    // the robot; the noise model only needs no images for its homing).
    const auto renderer = MakeRendererFor(clean->homing, config, plan, config.cleaner.edge_loop_closure);
    io::EnsureDirectory(flags->out);

    if (!clean->decisions.empty()) io::EnsureDirectory(clean->decisions);
    eval::CoverageDrawOptions decision_draw;
    decision_draw.robot_radius = config.robot.radius();
    decision_draw.robot_height = config.robot.height;
    decision_draw.px_per_metre = clean->px_per_metre;
    auto on_decision = [&](const planner::DecisionSnapshot& d) {
      if (clean->decisions.empty()) return;
      char name[64];
      std::snprintf(name, sizeof name, "/decision_%04d.png", d.index);
      eval::DrawDecision(plan, d, 12, decision_draw).SavePng(clean->decisions + name);
    };
    if (!clean->frames.empty()) io::EnsureDirectory(clean->frames);
    eval::CoverageDrawOptions frame_draw = decision_draw;
    auto on_frame = [&](const eval::RunFrame& f) {
      const eval::CoverageReport rep = eval::EvaluateCoverage(*f.floor, *f.cleaned);
      frame_draw.title = plan.name + "  t " + Fixed(f.status.time / 60.0, 1) + " min  coverage " +
                         Fixed(100 * rep.coverage, 1) + " %  part " + std::to_string(f.status.part) + " " +
                         planner::ToString(f.status.mode);
      char name[64];
      std::snprintf(name, sizeof name, "/frame_%05d.png", f.index);
      eval::DrawCoverage(plan, *f.floor, *f.cleaned, *f.path, frame_draw).SavePng(clean->frames + name);
    };
    ProgressBar bar("clean", 100.0);
    const eval::CleaningRunResult r = eval::RunCleaning(
        plan, c, flags->seed, homing, renderer.get(), [&bar](const planner::CleanerStatus& s, double cov) {
          bar.Update(100.0 * cov, "t " + Fixed(s.time / 60.0, 1) + " min, part " + std::to_string(s.part) + " " +
                                      planner::ToString(s.mode));
        },
        on_decision, clean->frames.empty() ? std::function<void(const eval::RunFrame&)>{} : on_frame,
        clean->frame_interval);
    bar.Finish();

    const std::string dir = flags->out + "/";
    eval::CoverageDrawOptions draw;
    draw.robot_radius = config.robot.radius();
    draw.robot_height = config.robot.height;
    draw.px_per_metre = clean->px_per_metre;
    draw.title = plan.name + ": coverage " + Fixed(100 * r.truth.coverage, 1) + " %, repeated " +
                 Fixed(100 * r.truth.repeated, 1) + " %, " + std::to_string(r.parts.size()) + " parts, seed " +
                 std::to_string(flags->seed);
    eval::DrawCoverage(plan, r.floor, *r.true_cleaned, r.true_path, draw).SavePng(dir + "coverage.png");
    draw.title = plan.name + ": the robot's occupancy map and estimated path (belief coverage " +
                 Fixed(100 * r.belief.coverage, 1) + " %)";
    eval::DrawBelief(plan, r.belief_grid, r.estimated_path, r.true_path, draw).SavePng(dir + "belief.png");
    draw.title = plan.name + ": robot's map, boundary found " + Fixed(100 * r.map_error.found_share, 1) + " %, far " +
                 Fixed(100 * r.map_error.far_share, 1) + " %";
    eval::DrawMapError(plan, r.belief_grid, r.map_error, draw).SavePng(dir + "map_error.png");
    eval::DrawMotionBreakdown(r.by_motion, r.transit_by_purpose_m, r.truth.cleanable_m2,
                              plan.name + ": path " + Fixed(r.path_length_m, 1) + " m, coverage " +
                                  Fixed(100 * r.truth.coverage, 1) + " %, repeated " + Fixed(100 * r.truth.repeated, 1) +
                                  " %")
        .SavePng(dir + "motion.png");
    draw.title = plan.name + ": repeated " + Fixed(100 * r.truth.repeated, 1) + " % of " +
                 Fixed(r.truth.cleaned_m2, 1) + " m^2 cleaned, by cause";
    eval::DrawRepeatCauses(plan, r.floor, r.repeat_causes, *r.true_cleaned, r.truth.cleaned_m2, draw)
        .SavePng(dir + "repeats.png");
    eval::WriteCoverageCountMap(*r.true_cleaned, dir + "coverage.yaml");
    occupancy::WriteRosOccupancyMap(r.belief_grid, dir + "occupancy.yaml");
    io::WriteFileAtomic(dir + "occupancy.bt", r.occupancy_bt);
    io::WriteFileAtomic(dir + "topomap.json", r.topomap_json);
    const eval::LocalizationSummary loc = eval::SummarizeLocalization(r.localization);
    if (!r.localization.empty()) {
      eval::DrawLocalizationError(r.localization, plan.name + ": the robot's estimate against the truth, seed " +
                                                      std::to_string(flags->seed) + " (" + clean->homing + ", " +
                                                      clean->localization + ")")
          .SavePng(dir + "localization.png");
      io::WriteFileAtomic(dir + "localization.csv", eval::LocalizationCsv(r.localization));
    }
    const eval::HomingAuditSummary homing_audit = eval::SummarizeHomingAudit(r.homing_audit);
    if (clean->homing_csv) io::WriteFileAtomic(dir + "homing.csv", eval::HomingAuditCsv(r.homing_audit));

    double decision_sum = 0.0, decision_max = 0.0, ompl_sum = 0.0;
    int failed_plans = 0;
    for (const auto& d : r.decisions) {
      decision_sum += d.wall_seconds;
      decision_max = std::max(decision_max, d.wall_seconds);
      ompl_sum += d.ompl_seconds;
      failed_plans += d.plans_failed;
    }
    const double transit_share = r.path_length_m > 0 ? r.transit_length_m / r.path_length_m : 0.0;
    // The paper's efficiency measure (§10.4) against the physical limit: 1 when every cell of the
    // cleanable floor is swept once by a port of the lane distance's width.
    const double path_ratio = r.truth.cleanable_m2 > 0.0
                                  ? r.path_length_m / (r.truth.cleanable_m2 / c.cleaner.cleaner.lane_distance)
                                  : 0.0;
    // What the planner predicted its parts would clean against what they did (by its belief),
    // and how many it chose while it distrusted their kind's predictions (gain_trust.hpp).
    double predicted_m2 = 0.0, realised_m2 = 0.0, lowest_trust = 1.0;
    int distrusted = 0;
    for (const auto& p : r.parts) {
      if (p.predicted_gain_m2 <= 0.0) continue;
      predicted_m2 += p.predicted_gain_m2;
      realised_m2 += p.belief_gain_m2;
      distrusted += p.gain_trust < 1.0;
      lowest_trust = std::min(lowest_trust, p.gain_trust);
    }
    nlohmann::json m = {
        {"plan", plan.source},
        {"seed", flags->seed},
        {"homing", clean->homing},
        {"localization", clean->localization},
        {"planner", clean->planner},
        {"dock", {c.dock.x, c.dock.y, c.dock.theta}},
        {"dock_source", dock_source},
        {"coverage", r.truth.coverage},
        {"repeated", r.truth.repeated},
        {"belief_coverage", r.belief.coverage},
        {"belief_repeated", r.belief.repeated},
        {"cleanable_m2", r.truth.cleanable_m2},
        {"cleaned_m2", r.truth.cleaned_m2},
        {"missed_m2", r.truth.missed_m2},
        {"missed_edge_m2", r.truth.missed_edge_m2},
        {"behind_tight_gaps_m2", r.truth.behind_tight_gap_m2},
        {"missed_behind_tight_gaps_m2", r.truth.missed_tight_m2},
        {"tight_gap_margin_m", c.coverage.tight_margin},
        {"path_length_m", r.path_length_m},
        {"path_ratio", path_ratio},
        {"transit_length_m", r.transit_length_m},
        {"transit_share", transit_share},
        {"sim_time_s", r.sim_time_s},
        {"wall_time_s", r.wall_time_s},
        {"parts", r.parts.size()},
        {"nodes", r.nodes},
        {"turns", r.turns},
        {"turn_angle_rad", r.turn_angle_rad},
        {"dock_error_m", r.dock_error_m},
        {"final_position_error_m", r.final_position_error_m},
        {"final_heading_error_rad", r.final_heading_error_rad},
        {"localization_error",
         {{"mean_position_error_m", loc.mean_position_error_m},
          {"max_position_error_m", loc.max_position_error_m},
          {"max_abs_heading_error_rad", loc.max_abs_heading_error_rad},
          {"lost_share", loc.lost_share},
          {"lost_threshold_m", eval::kLostPositionError},
          {"first_lost_time_s", loc.first_lost_time_s},
          {"heading_lost_share", loc.heading_lost_share},
          {"heading_lost_threshold_rad", eval::kLostHeadingError},
          {"first_heading_lost_time_s", loc.first_heading_lost_time_s}}},
        {"map_node_error", {{"all", NodeErrorJson(r.node_error)}, {"wall_trail", NodeErrorJson(r.wall_node_error)}}},
        {"map_error",
         {{"true_boundary_cells", r.map_error.true_boundary_cells},
          {"found_share", r.map_error.found_share},
          {"belief_occupied_cells", r.map_error.belief_occupied_cells},
          {"far_share", r.map_error.far_share},
          {"mean_offset_m", r.map_error.mean_offset_m},
          {"p95_offset_m", r.map_error.p95_offset_m}}},
        {"wheel_scale", r.wheel_scale},
        {"homing_gated", r.homing_gated},
        {"homing_outlier", r.homing_outlier},
        {"homing_releases", r.homing_releases},
        {"homing_results",
         {{"calls", r.homing_audit.size()},
          {"valid", homing_audit.valid},
          {"median_abs_compass_error_rad", homing_audit.median_abs_compass_error_rad},
          {"false_compass_share", homing_audit.false_compass_share},
          {"false_compass_threshold_rad", eval::kFalseCompassError},
          {"full_searches", homing_audit.full_searches},
          {"full_search_valid", homing_audit.full_search_valid}}},
        {"returned_home", r.returned_home},
        {"return_end", r.return_end},
        {"edge_pass_m", r.edge_pass.length_m},
        {"edge_pass_end", r.edge_pass.end},
        {"edge_pass_bumps", r.edge_pass.bumps},
        {"edge_pass_wedges", r.edge_pass.wedges},
        {"edge_pass_reverse_m", r.edge_pass.reverse_length_m},
        {"edge_pass_reverse_end", r.edge_pass.reverse_end},
        {"edge_pass_reverse_bumps", r.edge_pass.reverse_bumps},
        {"parts_after_edge_pass", r.edge_pass.parts_after},
        {"island_passes", r.edge_pass.islands},
        {"island_passes_closed", r.edge_pass.island_closed},
        {"island_passes_m", r.edge_pass.island_length_m},
        {"island_passes_bumps", r.edge_pass.island_bumps},
        {"parts_after_edge_pass_m2", r.edge_pass.parts_after_gain_m2},
        {"edge_loop_references", r.edge_pass.loop_closure.references},
        {"edge_loop_matched", r.edge_pass.loop_closure.matched},
        {"edge_loop_match_travel_m", r.edge_pass.loop_closure.match_travel_m},
        {"edge_loop_best_share", r.edge_pass.loop_closure.best_share},
        {"edge_loop_correction_m", r.edge_pass.loop_closure.correction_m},
        {"edge_loop_correction_rad", r.edge_pass.loop_closure.correction_rad},
        {"stages", StagesJson(r.stages)},
        {"sweeps",
         {{"count", r.sweeps.sweeps},
          {"fruitless", r.sweeps.fruitless},
          {"planned_m2", r.sweeps.planned_m2},
          {"cleaned_m2", r.sweeps.cleaned_m2},
          {"abandoned_m2", r.sweeps.abandoned_m2},
          {"end", r.sweeps.end}}},
        {"relocalization_searches", RelocalizationJson(r.relocalizations)},
        {"collisions", r.collisions},
        {"planner_decisions", r.decisions.size()},
        {"planner_decision_mean_s", r.decisions.empty() ? 0.0 : decision_sum / double(r.decisions.size())},
        {"planner_decision_max_s", decision_max},
        {"ompl_total_s", ompl_sum},
        {"transit_plans_failed", failed_plans},
        {"parts_predicted_m2", predicted_m2},
        {"parts_realised_m2", realised_m2},
        {"parts_distrusted", distrusted},
        {"parts_lowest_trust", lowest_trust},
    };
    nlohmann::json by_motion = nlohmann::json::object();
    for (const eval::MotionShare& ms : r.by_motion)
      by_motion[ms.motion] = {{"length_m", ms.length_m}, {"cleaned_m2", ms.cleaned_m2}, {"repeated", ms.repeated}};
    m["by_motion"] = by_motion;
    m["without_transit"] = {{"coverage", r.without_transit.coverage}, {"repeated", r.without_transit.repeated}};
    nlohmann::json by_cause = nlohmann::json::object();
    for (size_t k = 1; k < eval::kRepeatCauses; ++k)
      by_cause[eval::ToString(eval::RepeatCause(k))] = r.repeat_causes.m2[k];
    m["repeated_by_cause_m2"] = by_cause;
    m["transit_by_purpose_m"] = r.transit_by_purpose_m;
    if (r.first_plan) {
      double planning_sum = 0.0, planning_max = 0.0;
      for (const planner::PlanRecord& p : r.plans) {
        planning_sum += p.wall_seconds;
        planning_max = std::max(planning_max, p.wall_seconds);
      }
      m["coverage_plans"] = {{"plans", r.plans.size()}, {"planning_wall_s", planning_sum}, {"planning_max_wall_s", planning_max}};
      io::WriteFileAtomic(dir + "plan.json", PlanJson(*r.first_plan, r.plans).dump(2) + "\n");
      draw.title = plan.name + ": the first coverage plan on the robot's map, " + std::to_string(r.first_plan->rooms.size()) +
                   " rooms, " + std::to_string(r.first_plan->tour.size()) + " cells, " + std::to_string(r.plans.size() - 1) +
                   " replans";
      eval::DrawCoveragePlan(plan, *r.first_plan, draw).SavePng(dir + "plan.png");
    }
    io::WriteFileAtomic(dir + "metrics.json", m.dump(2) + "\n");

    std::ostringstream sum;
    sum << plan.name << " (" << plan.source << "), seed " << flags->seed << ", homing " << clean->homing
        << ", localization " << clean->localization << "\n";
    sum << "dock (" << Fixed(c.dock.x, 3) << ", " << Fixed(c.dock.y, 3) << ", " << Fixed(c.dock.theta, 3) << ") from "
        << dock_source << "\n";
    sum << "coverage " << Fixed(100 * r.truth.coverage, 1) << " % of " << Fixed(r.truth.cleanable_m2, 2)
        << " m^2 cleanable floor (missed " << Fixed(r.truth.missed_m2, 2) << " m^2, " << Fixed(r.truth.missed_edge_m2, 2)
        << " of it within " << Fixed(eval::kEdgeBand, 2) << " m of an obstacle), repeated "
        << Fixed(100 * r.truth.repeated, 1) << " %; the robot believes " << Fixed(100 * r.belief.coverage, 1) << " %\n";
    if (c.coverage.tight_margin > 0.0 && r.truth.cleanable_m2 > 0.0)
      sum << "of the cleanable floor, " << Fixed(r.truth.behind_tight_gap_m2, 2) << " m^2 ("
          << Fixed(100 * r.truth.behind_tight_gap_m2 / r.truth.cleanable_m2, 1) << " %) lies behind gaps the body passes with less than "
          << Fixed(c.coverage.tight_margin, 2) << " m to spare each side; " << Fixed(r.truth.missed_tight_m2, 2)
          << " m^2 of it missed\n";
    sum << r.parts.size() << " parts, " << r.nodes << " map nodes, path " << Fixed(r.path_length_m, 1)
        << " m (transit " << Fixed(100 * transit_share, 1) << " %), " << r.turns << " turns, "
        << Fixed(r.sim_time_s / 60.0, 1) << " min simulated in " << Fixed(r.wall_time_s, 1) << " s\n";
    sum << "path ratio " << Fixed(path_ratio, 2) << " (path / (cleanable floor / lane distance): 1 sweeps every cell once)\n";
    sum << "stages (simulated min, estimated path m, floor cleaned m^2 by the robot's account):";
    for (size_t k = 0; k < r.stages.size(); ++k) {
      const planner::StageRecord& st = r.stages[k];
      sum << (k ? "; " : " ") << planner::ToString(st.stage);
      if (st.outcome == planner::StageOutcome::kSkipped) {
        sum << " skipped";
        continue;
      }
      sum << " " << Fixed((st.end_s - st.start_s) / 60.0, 1) << ", " << Fixed(st.path_m, 1) << ", " << Fixed(st.cleaned_m2, 2);
      if (st.outcome == planner::StageOutcome::kOutOfTime) sum << " (out of time)";
    }
    sum << "\n";
    if (r.first_plan) {
      int done = 0, skipped = 0;
      for (const planner::PlanRecord& p : r.plans) {
        done += p.steps_done;
        skipped += p.steps_skipped;
      }
      sum << "coverage plan (plan.png, plan.json): " << r.first_plan->rooms.size() << " rooms, "
          << r.first_plan->tour.size() << " cells, tour " << Fixed(r.first_plan->tour_length_m, 1) << " m between cells, lanes "
          << Fixed(r.first_plan->lane_length_m, 1) << " m; planned " << r.plans.size() << " times (";
      for (size_t k = 1; k < r.plans.size(); ++k)
        sum << (k > 1 ? ", " : "") << planner::ToString(r.plans[k - 1].deviation);
      sum << (r.plans.size() > 1 ? ")" : "no discrepancy)") << "; " << done << " cells driven, " << skipped << " skipped\n";
    }
    sum << "path by motion (length, floor it alone swept, of that repeated):";
    for (size_t k = 0; k < r.by_motion.size(); ++k) {
      const eval::MotionShare& ms = r.by_motion[k];
      sum << (k ? "; " : " ") << ms.motion << " " << Fixed(ms.length_m, 1) << " m, " << Fixed(ms.cleaned_m2, 1)
          << " m^2, " << Fixed(100 * ms.repeated, 0) << " %";
    }
    sum << "\nwithout the transits (the port off on the way): coverage " << Fixed(100 * r.without_transit.coverage, 1)
        << " %, repeated " << Fixed(100 * r.without_transit.repeated, 1) << " %";
    sum << "\nrepeated floor by cause (repeats.png):";
    for (size_t k = 1; k < eval::kRepeatCauses; ++k)
      sum << (k > 1 ? "; " : " ") << eval::ToString(eval::RepeatCause(k)) << " " << Fixed(r.repeat_causes.m2[k], 2) << " m^2";
    sum << "\ntransit by purpose:";
    const char* sep = " ";
    for (const auto& [purpose, length] : r.transit_by_purpose_m) {
      sum << sep << purpose << " " << Fixed(length, 1) << " m";
      sep = ", ";
    }
    sum << "\n";
    sum << "parts after the first: predicted " << Fixed(predicted_m2, 1) << " m^2, cleaned " << Fixed(realised_m2, 1)
        << " m^2 by the robot's account";
    if (distrusted > 0)
      sum << "; " << distrusted << " chosen while their kind's predictions were distrusted (trust down to "
          << Fixed(lowest_trust, 2) << ")";
    sum << "\n";
    sum << "edge pass along the walls: " << Fixed(r.edge_pass.length_m, 1) << " m, " << r.edge_pass.bumps
        << " bumps, " << r.edge_pass.wedges << " times wedged (backed out, went round), ended: " << r.edge_pass.end;
    if (r.edge_pass.reverse_end != "not run")
      sum << "; the other way round from the dock: " << Fixed(r.edge_pass.reverse_length_m, 1) << " m, "
          << r.edge_pass.reverse_bumps << " bumps, ended: " << r.edge_pass.reverse_end;
    if (r.edge_pass.loop_closure.references > 0)
      sum << "; loop closure by its start's views: "
          << (r.edge_pass.loop_closure.matched ? "matched after " + Fixed(r.edge_pass.loop_closure.match_travel_m, 1) + " m, the estimate moved " +
                                             Fixed(r.edge_pass.loop_closure.correction_m, 2) + " m and " +
                                             Fixed(r.edge_pass.loop_closure.correction_rad, 2) + " rad"
                                       : "no match (nearest view " + Fixed(r.edge_pass.loop_closure.best_share, 2) + " of the stretch's scale)");
    if (r.edge_pass.islands >= 0)
      sum << "; round " << r.edge_pass.islands << " islands it never went round (" << r.edge_pass.island_closed
          << " loops closed), " << Fixed(r.edge_pass.island_length_m, 1) << " m, " << r.edge_pass.island_bumps << " bumps";
    if (r.edge_pass.parts_after >= 0)
      sum << "; then " << r.edge_pass.parts_after << " parts on the floor it scanned, "
          << Fixed(r.edge_pass.parts_after_gain_m2, 2) << " m^2 by the robot's account";
    sum << "\n";
    sum << "sweeps over the leftovers: " << r.sweeps.sweeps << " (" << r.sweeps.fruitless << " cleaned less than "
        << Fixed(c.cleaner.sweep.min_gain, 2) << " m^2), planned " << Fixed(r.sweeps.planned_m2, 2) << " m^2, cleaned "
        << Fixed(r.sweeps.cleaned_m2, 2) << " m^2 by the robot's account, " << Fixed(r.sweeps.abandoned_m2, 2)
        << " m^2 given up; ended: " << r.sweeps.end << "\n";
    if (!r.relocalizations.empty()) {
      const auto moved = std::count_if(r.relocalizations.begin(), r.relocalizations.end(),
                                       [](const planner::RelocalizationRecord& x) { return x.decision.pose.has_value(); });
      sum << "relocalization: " << r.relocalizations.size() << " whole-map searches, " << moved
          << " moved the estimate\n";
    }
    sum << (r.returned_home ? "returned to the dock by its own estimate"
                            : "did NOT manage to return to the dock (the way home ended: " + r.return_end + ")")
        << "; truly " << Fixed(r.dock_error_m, 3) << " m from it; " << r.collisions << " collisions\n";
    {
      const eval::MapErrorOptions mo;
      sum << "the robot's map against the plan (map_error.png): " << Fixed(100 * r.map_error.found_share, 1)
          << " % of the true obstacle boundary within " << Fixed(mo.found_distance, 2) << " m of a wall it drew; "
          << Fixed(100 * r.map_error.far_share, 1) << " % of its walls more than " << Fixed(mo.far_distance, 2)
          << " m from any obstacle (mean " << Fixed(r.map_error.mean_offset_m, 3) << " m, 95 % within "
          << Fixed(r.map_error.p95_offset_m, 2) << " m)\n";
    }
    sum << "final estimate: " << Fixed(r.final_position_error_m, 3) << " m and " << Fixed(r.final_heading_error_rad, 3)
        << " rad off the true pose\n";
    sum << "estimate during the run: mean " << Fixed(loc.mean_position_error_m, 3) << " m, max "
        << Fixed(loc.max_position_error_m, 2) << " m off; more than " << Fixed(eval::kLostPositionError, 1) << " m off "
        << Fixed(100 * loc.lost_share, 1) << " % of the time";
    if (loc.first_lost_time_s >= 0.0) sum << ", first at " << Fixed(loc.first_lost_time_s / 60.0, 1) << " min";
    sum << "; heading more than " << Fixed(eval::kLostHeadingError, 1) << " rad off "
        << Fixed(100 * loc.heading_lost_share, 1) << " % of the time";
    if (loc.first_heading_lost_time_s >= 0.0)
      sum << ", first at " << Fixed(loc.first_heading_lost_time_s / 60.0, 1) << " min";
    sum << " (localization.png)\n";
    sum << "homing: " << homing_audit.valid << " landmark results, median compass error "
        << Fixed(homing_audit.median_abs_compass_error_rad, 3) << " rad, " << Fixed(100 * homing_audit.false_compass_share, 1)
        << " % more than " << Fixed(eval::kFalseCompassError, 1) << " rad off";
    if (homing_audit.full_searches > 0)
      sum << "; " << homing_audit.full_searches << " full searches (place searches, dock view)";
    if (r.homing_gated > 0) sum << "; " << r.homing_gated << " kept out by the filter's compass gate";
    sum << "; the filter allows for " << Fixed(100 * r.homing_outlier, 1) << " % outliers";
    if (r.homing_releases > 0) sum << " and widened its cloud " << r.homing_releases << " times after results no particle explained";
    sum << (clean->homing_csv ? " (homing.csv)\n" : "\n");
    io::WriteFileAtomic(dir + "summary.txt", sum.str());
    std::fputs(sum.str().c_str(), stdout);
  });
}

}  // namespace meander::app
