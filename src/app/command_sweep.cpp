// `meander sweep CONFIG --out DIR`: many part runs over parameters and seeds — the paper's Fig. 11
// (k_odo x landmark regime x 20 seeds, homing noise model). Every run is an independent job with
// its own seed; the jobs run on all cores and the outputs do not depend on the thread count.

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/core/error.hpp"
#include "meander/core/progress.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/io/config_loader.hpp"
#include "meander/world/floor_plan_loader.hpp"
#include "part_outputs.hpp"

namespace meander::app {
namespace {

// The sweep file (configs/paper_fig11.yaml). Strict: every key known, every value in range.
struct SweepSpec {
  std::string plan;                  // floor plan path, relative to the working directory
  std::string homing = "noise";      // noise | minwarp
  int seeds = 20;                    // runs per point (§8.2: 20)
  uint64_t first_seed = 1;           // seeds first_seed .. first_seed + seeds - 1
  std::vector<double> k_odo;         // [m] values of filter.k_odo (lanes, turns, switches)
  std::vector<std::string> regimes;  // landmark regimes (alternate, fb, fbc)
  std::vector<std::string> settings; // "section.key=value" overrides applied to every run
};

SweepSpec LoadSweepSpec(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open the sweep file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(path, "", "must be a mapping with plan, k_odo, regimes, ...");
  SweepSpec s;
  const std::set<std::string> known = {"plan", "homing", "seeds", "first_seed", "k_odo", "regimes", "settings"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key))
      throw InputError(path, key, "unknown key; allowed: plan, homing, seeds, first_seed, k_odo, regimes, settings");
  }
  try {
    if (!root["plan"]) throw InputError(path, "plan", "missing (the floor plan file)");
    s.plan = root["plan"].as<std::string>();
    if (root["homing"]) s.homing = root["homing"].as<std::string>();
    if (root["seeds"]) s.seeds = root["seeds"].as<int>();
    if (root["first_seed"]) s.first_seed = root["first_seed"].as<uint64_t>();
    if (!root["k_odo"] || !root["k_odo"].IsSequence() || root["k_odo"].size() == 0)
      throw InputError(path, "k_odo", "missing or empty (a list of odometry gains in [0, 1])");
    for (const auto& v : root["k_odo"]) s.k_odo.push_back(v.as<double>());
    if (!root["regimes"] || !root["regimes"].IsSequence() || root["regimes"].size() == 0)
      throw InputError(path, "regimes", "missing or empty (a list of alternate, fb, fbc)");
    for (const auto& v : root["regimes"]) s.regimes.push_back(RegimeFromArgument(v.as<std::string>(), "regimes"));
    if (root["settings"])
      for (const auto& v : root["settings"]) s.settings.push_back(v.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("wrong value type: ") + e.what());
  }
  if (s.seeds < 1 || s.seeds > 10000) throw InputError(path, "seeds", "must be in [1, 10000]");
  for (double k : s.k_odo)
    if (!(k >= 0.0 && k <= 1.0)) throw InputError(path, "k_odo", "values must be in [0, 1]");
  return s;
}

struct SweepFlags {
  CommonFlags common;
  std::string sweep_file;
  int threads = 0;
};

void RunSweep(const SweepFlags& f) {
  const SweepSpec spec = LoadSweepSpec(f.sweep_file);
  CommonFlags common = f.common;
  common.sets.insert(common.sets.begin(), spec.settings.begin(), spec.settings.end());
  const AppConfig base = LoadAppConfig(common);
  const world::FloorPlan plan = world::LoadFloorPlan(spec.plan);
  const eval::HomingFactory homing = MakeHomingFactory(spec.homing, base, "homing");
  const std::unique_ptr<world::PanoramicRenderer> renderer = MakeRendererFor(spec.homing, base, plan);
  io::EnsureDirectory(f.common.out);

  struct Job {
    size_t k, regime;
    uint64_t seed;
  };
  std::vector<Job> jobs;
  for (size_t k = 0; k < spec.k_odo.size(); ++k)
    for (size_t r = 0; r < spec.regimes.size(); ++r)
      for (int s = 0; s < spec.seeds; ++s) jobs.push_back({k, r, spec.first_seed + static_cast<uint64_t>(s)});
  std::vector<eval::PartRunResult> results(jobs.size());
  ProgressBar bar("sweep", static_cast<double>(jobs.size()));
  eval::ParallelFor(
      static_cast<int>(jobs.size()), f.threads,
      [&](int i) {
        const Job& job = jobs[static_cast<size_t>(i)];
        AppConfig config = base;
        config.filter.k_odo = spec.k_odo[job.k];
        config.landmarks.regime = spec.regimes[job.regime];
        eval::PartExperimentConfig experiment = MakePartExperimentConfig(config, plan, std::nullopt);
        experiment.keep_clouds = false;
        eval::PartRunResult r = eval::RunPartExperiment(plan, experiment, job.seed, homing, renderer.get());
        r.true_path.clear();  // the sweep keeps only the measures
        r.estimated_path.clear();
        r.nodes.clear();
        results[static_cast<size_t>(i)] = std::move(r);
      },
      [&](int done) { bar.Update(done); });
  bar.Finish();

  // Per-run CSV, summary CSV and JSON, grouped by (k_odo, regime).
  std::ostringstream runs_csv, summary_csv;
  runs_csv << "k_odo,regime," << MeasuresCsv({});
  summary_csv << "k_odo,regime,runs,posdiff,posdiff_std,lanedev,lanedev_std,fitdev,fitdev_std,fitangdev,"
                 "fitangdev_std,angdiff,angdiff_std\n";
  nlohmann::json points = nlohmann::json::array();
  const char* names[] = {"posdiff", "lanedev", "fitdev", "fitangdev", "angdiff"};
  std::map<std::string, std::vector<PlotSeries>> panels;
  const io::Rgb colours[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189}};
  for (size_t r = 0; r < spec.regimes.size(); ++r)
    for (const char* name : names)
      panels[name].push_back({spec.regimes[r], colours[r % 5], {}, {}});
  for (size_t k = 0; k < spec.k_odo.size(); ++k) {
    for (size_t r = 0; r < spec.regimes.size(); ++r) {
      std::vector<eval::PartRunResult> group;
      for (size_t i = 0; i < jobs.size(); ++i)
        if (jobs[i].k == k && jobs[i].regime == r) group.push_back(results[i]);
      char prefix[96];
      std::snprintf(prefix, sizeof prefix, "%g,%s,", spec.k_odo[k], spec.regimes[r].c_str());
      const std::string rows = MeasuresCsv(group, "", prefix);
      runs_csv << rows.substr(rows.find('\n') + 1);
      const nlohmann::json m = MeasuresJson(group);
      summary_csv << prefix << group.size();
      for (const char* name : names) {
        const auto& e = m[name];
        summary_csv << ',' << (e["mean"].is_null() ? std::string("nan") : std::to_string(e["mean"].get<double>()))
                    << ',' << (e["std"].is_null() ? std::string("nan") : std::to_string(e["std"].get<double>()));
        auto& series = panels[name][r];
        series.x.push_back(spec.k_odo[k]);
        series.y.push_back(e["mean"].is_null() ? std::nan("") : e["mean"].get<double>());
      }
      summary_csv << '\n';
      points.push_back({{"k_odo", spec.k_odo[k]}, {"regime", spec.regimes[r]}, {"measures", m}});
    }
  }
  nlohmann::json j;
  j["command"] = "sweep";
  j["sweep_file"] = f.sweep_file;
  j["plan"] = spec.plan;
  j["homing"] = spec.homing;
  j["seeds"] = spec.seeds;
  j["first_seed"] = spec.first_seed;
  j["points"] = points;
  io::WriteFileAtomic(f.common.out + "/sweep_runs.csv", runs_csv.str());
  io::WriteFileAtomic(f.common.out + "/sweep.csv", summary_csv.str());
  io::WriteFileAtomic(f.common.out + "/sweep.json", j.dump(2) + "\n");

  // Fig. 11: four panels against k_odo on a log axis.
  io::Canvas canvas(1200, 900);
  const char* shown[] = {"posdiff", "lanedev", "fitdev", "fitangdev"};
  const char* units[] = {"[m]", "[m]", "[m]", "[rad]"};
  for (int p = 0; p < 4; ++p) {
    const int left = 90 + (p % 2) * 600, top = 60 + (p / 2) * 430;
    DrawLogXPanel(canvas, left, top, 480, 320, shown[p], units[p], panels[shown[p]]);
  }
  char title[160];
  std::snprintf(title, sizeof title, "Fig. 11: %s homing, %d seeds per point, plan %s", spec.homing.c_str(),
                spec.seeds, plan.name.c_str());
  canvas.TextPx(20, 24, title, {0, 0, 0}, 0.55, 1);
  canvas.SavePng(f.common.out + "/sweep.png");
  std::printf("%zu runs; wrote %s/sweep.csv, sweep_runs.csv, sweep.json, sweep.png\n", jobs.size(),
              f.common.out.c_str());
}

}  // namespace

void RegisterSweepCommand(CLI::App& app) {
  auto f = std::make_shared<SweepFlags>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Many part runs over k_odo x landmark regime x seeds (paper Fig. 11); CSV, JSON and a plot");
  cmd->add_option("SWEEP", f->sweep_file, "Sweep file, e.g. configs/paper_fig11.yaml")->required();
  AddConfigFlags(cmd, f->common);
  AddOutFlag(cmd, f->common, true, "Output folder: sweep.csv, sweep_runs.csv, sweep.json, sweep.png");
  cmd->add_option("--threads", f->threads, "Worker threads, 0 = all cores (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  cmd->callback([f]() { RunSweep(*f); });
}

}  // namespace meander::app
