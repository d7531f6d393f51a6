#pragma once
// Shared by `meander part` and `meander sweep`: wiring the configuration into a part experiment,
// the homing-method factory, and the outputs (metrics JSON/CSV, trajectory pictures, sweep plot).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app_config.hpp"
#include "meander/eval/part_experiment.hpp"
#include "meander/io/canvas.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/panoramic_renderer.hpp"

namespace meander::app {

// The §8 experiment's configuration from the app configuration; the start is `start` if given,
// else the plan's dock (InputError naming the plan's `dock` when it has none).
eval::PartExperimentConfig MakePartExperimentConfig(const AppConfig& config, const world::FloorPlan& plan,
                                                    const std::optional<Pose2>& start);

// The homing method by name: "noise" (the paper's noise model, §5.4) or "minwarp" (min-warping on
// rendered panoramas, §2/§5.5). Throws InputError(field, ...) for any other name.
eval::HomingFactory MakeHomingFactory(const std::string& name, const AppConfig& config,
                                      const std::string& field = "--homing");
bool HomingNeedsImages(const std::string& name);
// A renderer for the plan when the homing method needs images (or camera_anyway), else null.
std::unique_ptr<world::PanoramicRenderer> MakeRendererFor(const std::string& homing, const AppConfig& config,
                                                          const world::FloorPlan& plan,
                                                          bool camera_anyway = false);

// The regime names of the command line: alternate|fb|fbc, or the selector's own names.
std::string RegimeFromArgument(const std::string& arg, const std::string& field = "--regime");

// {"mean", "std", "values"} for each of the five measures (NaN as null).
nlohmann::json MeasuresJson(const std::vector<eval::PartRunResult>& runs);
// One CSV row per run: seed, the five measures, lanes, nodes, cycles, collisions, end.
std::string MeasuresCsv(const std::vector<eval::PartRunResult>& runs, const std::string& prefix_header = "",
                        const std::string& prefix = "");
double Mean(const std::vector<double>& v);
double StdDev(const std::vector<double>& v);

struct PartPictureOptions {
  int detailed_run = 0;    // this run's estimate (dashed), nodes and clouds are drawn
  bool clouds = false;     // particle clouds at the detailed run's nodes
  int max_true_paths = 20; // true paths of the first runs (solid)
  std::string title;
};
// Fig. 10/12/13-like picture: the plan, the true paths (solid), one run's estimated path
// (dashed) and its map node estimates (crosses) with optional clouds.
io::Canvas DrawPartRuns(const world::FloorPlan& plan, const std::vector<eval::PartRunResult>& runs,
                        const PartPictureOptions& options);

// The particle cloud's spread over one run (Fig. 15): one CSV row per control cycle (step, lane,
// node, var_x, var_y, cov_xy [m²], sd_x, sd_y, signed sqrt|cov_xy| [m], ellipse area [m²]).
std::string CloudSpreadCsv(const eval::PartRunResult& run);
// Two panels against the prediction step: top, sqrt(var x), sqrt(var y) and sqrt|cov xy| with
// the sign of cov xy (the paper's Fig. 15) [mm]; bottom, the 1-sigma ellipse area pi*sqrt(det)
// [cm²]. Grey vertical lines mark the start of each lane. Throws std::invalid_argument when the
// run has no spread recorded (keep_spread off).
io::Canvas DrawCloudSpread(const eval::PartRunResult& run, const std::string& title);

// A line plot with a log x axis: one panel, several series. Used for the Fig. 11 sweep.
struct PlotSeries {
  std::string label;
  io::Rgb colour;
  std::vector<double> x, y;
};
void DrawLogXPanel(io::Canvas& canvas, int left, int top, int width, int height, const std::string& title,
                   const std::string& y_label, const std::vector<PlotSeries>& series);

}  // namespace meander::app
