// `meander part PLAN --runs N --homing noise --out DIR`: the paper's single-part experiment
// (§8.2–8.3) for N seeds in parallel; metrics (§7) as JSON and CSV and a Fig. 10/12/13 picture.

#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/core/error.hpp"
#include "meander/core/progress.hpp"
#include "meander/io/atomic_file.hpp"
#include "part_outputs.hpp"
#include "plan_argument.hpp"

namespace meander::app {
namespace {

struct PartFlags {
  CommonFlags common;
  PlanArgument plan;
  int runs = 20;
  std::string homing = "noise";
  std::string regime;  // empty: the configuration's landmarks.regime
  double k_odo = -1.0; // < 0: the configuration's filter.k_odo
  bool odometry_only = false;
  bool clouds = false;
  int threads = 0;
  std::string start;   // "x,y,theta"; empty: the plan's dock
};

Pose2 ParseStart(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("command line", "--start", "'" + s + "' is not x,y,theta (metres, metres, radians)");
    }
  }
  if (v.size() != 3) throw InputError("command line", "--start", "'" + s + "' is not x,y,theta (three numbers)");
  return {v[0], v[1], WrapAngle(v[2])};
}

void RunPart(const PartFlags& f) {
  AppConfig config = LoadAppConfig(f.common);
  if (!f.regime.empty()) config.landmarks.regime = RegimeFromArgument(f.regime);
  if (f.k_odo >= 0.0) config.filter.k_odo = f.k_odo;
  if (f.odometry_only) {
    // §8.1, Fig. 10: prediction without uncertainty and no correction at all.
    config.filter.k_odo = 0.0;
    config.filter.k_odo_first_lane = 0.0;
    config.part.corrections = false;
  }
  const world::FloorPlan plan = LoadPlanArgument(f.plan, config.robot);
  const std::optional<Pose2> start = f.start.empty() ? std::nullopt : std::optional<Pose2>(ParseStart(f.start));
  eval::PartExperimentConfig experiment = MakePartExperimentConfig(config, plan, start);
  experiment.keep_clouds = f.clouds;
  experiment.keep_spread = true;  // cloud_area.csv/png of the first run (Fig. 15)
  const eval::HomingFactory homing = MakeHomingFactory(f.homing, config);
  const std::unique_ptr<world::PanoramicRenderer> renderer = MakeRendererFor(f.homing, config, plan);
  io::EnsureDirectory(f.common.out);

  std::vector<uint64_t> seeds;
  for (int i = 0; i < f.runs; ++i) seeds.push_back(f.common.seed + static_cast<uint64_t>(i));
  ProgressBar bar("part", f.runs);
  const std::vector<eval::PartRunResult> runs = eval::RunPartExperiments(
      plan, experiment, seeds, homing, renderer.get(), f.threads, [&](int done) { bar.Update(done); });
  bar.Finish();

  nlohmann::json j;
  j["command"] = "part";
  j["plan"] = f.plan.path;
  j["runs"] = f.runs;
  j["seeds"] = seeds;
  j["homing"] = f.homing;
  j["regime"] = config.landmarks.regime;
  j["k_odo"] = config.filter.k_odo;
  j["k_odo_first_lane"] = config.filter.k_odo_first_lane;
  j["odometry_only"] = f.odometry_only;
  j["start"] = {experiment.start.x, experiment.start.y, experiment.start.theta};
  j["measures"] = MeasuresJson(runs);
  nlohmann::json per_run = nlohmann::json::array();
  for (const auto& r : runs)
    per_run.push_back({{"seed", r.seed}, {"lanes", r.lanes}, {"nodes", r.nodes.size()}, {"cycles", r.cycles},
                       {"collisions", r.collisions}, {"homing_calls", r.homing_calls}, {"end", r.end_reason}});
  j["per_run"] = per_run;
  io::WriteFileAtomic(f.common.out + "/metrics.json", j.dump(2) + "\n");
  io::WriteFileAtomic(f.common.out + "/metrics.csv", MeasuresCsv(runs));

  PartPictureOptions pic;
  pic.clouds = f.clouds;
  char title[200];
  std::snprintf(title, sizeof title, "%s, %s homing, %s, k_odo %g, %d runs", plan.name.c_str(), f.homing.c_str(),
                f.odometry_only ? "odometry only" : config.landmarks.regime.c_str(), config.filter.k_odo, f.runs);
  pic.title = title;
  world::FloorPlan drawn = plan;  // the dock marker at the start actually used (--start)
  drawn.dock = experiment.start;
  DrawPartRuns(drawn, runs, pic).SavePng(f.common.out + "/part.png");
  // Fig. 15: the first run's particle-cloud spread over time.
  io::WriteFileAtomic(f.common.out + "/cloud_area.csv", CloudSpreadCsv(runs.front()));
  DrawCloudSpread(runs.front(), std::string(title) + ", seed " + std::to_string(runs.front().seed))
      .SavePng(f.common.out + "/cloud_area.png");

  const nlohmann::json& m = j["measures"];
  std::printf("%d runs: posdiff %.4f  lanedev %.4f  fitdev %.4f  fitangdev %.4f  angdiff %.4f  (means)\n", f.runs,
              m["posdiff"]["mean"].is_null() ? 0.0 : m["posdiff"]["mean"].get<double>(),
              m["lanedev"]["mean"].is_null() ? 0.0 : m["lanedev"]["mean"].get<double>(),
              m["fitdev"]["mean"].is_null() ? 0.0 : m["fitdev"]["mean"].get<double>(),
              m["fitangdev"]["mean"].is_null() ? 0.0 : m["fitangdev"]["mean"].get<double>(),
              m["angdiff"]["mean"].is_null() ? 0.0 : m["angdiff"]["mean"].get<double>());
  std::printf("wrote %s/metrics.json, metrics.csv, part.png, cloud_area.csv, cloud_area.png\n", f.common.out.c_str());
}

}  // namespace

void RegisterPartCommand(CLI::App& app) {
  auto f = std::make_shared<PartFlags>();
  CLI::App* cmd = app.add_subcommand(
      "part", "One meander part (paper §8): N seeded runs, lane measures (§7), a trajectory picture");
  AddPlanArgument(cmd, f->plan);
  AddConfigFlags(cmd, f->common);
  AddSeedFlag(cmd, f->common);
  AddOutFlag(cmd, f->common, true, "Output folder: metrics.json, metrics.csv, part.png, cloud_area.csv/png (Fig. 15, first run)");
  cmd->add_option("--runs", f->runs, "Runs with seeds seed, seed+1, ... [1, 10000]")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--homing", f->homing, "Homing method: noise (noise model, §5.4) or minwarp (§2, rendered views)")
      ->capture_default_str();
  cmd->add_option("--regime", f->regime,
                  "Landmark regime (§8.2): alternate, fb (forward+backward), fbc (forward+backward+closest); "
                  "default: landmarks.regime of the configuration");
  cmd->add_option("--k-odo", f->k_odo, "Odometry noise gain on lanes, turns and switches [m], [0, 1] (§8.2: 0.006)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--odometry-only", f->odometry_only, "k_odo = 0 and no corrections: Fig. 10's drift");
  cmd->add_flag("--clouds", f->clouds, "Draw the particle clouds at the map nodes of the first run");
  cmd->add_option("--threads", f->threads, "Worker threads, 0 = all cores (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  cmd->add_option("--start", f->start, "Start pose x,y,theta [m, m, rad] instead of the plan's dock");
  cmd->callback([f]() { RunPart(*f); });
}

}  // namespace meander::app
