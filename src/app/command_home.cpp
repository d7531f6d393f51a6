// `meander home SNAPSHOT CURRENT`: min-warping (paper §2) on two panoramic images in the
// conventions of DESIGN.md §3. Prints the home angle (direction from the current position toward
// the snapshot's, in the current robot frame), the compass (θ_snapshot − θ_current) and the best
// match value; --json prints one JSON object instead; --map writes the (α, ψ) match table.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/homing/min_warp.hpp"
#include "meander/io/canvas.hpp"
#include "meander/io/image_io.hpp"

namespace meander::app {
namespace {

struct HomeFlags {
  CommonFlags common;
  std::string snapshot, current, map, prediction;
  bool json = false;
};

// "home_angle,compass" in radians.
homing::HomingPrediction ParsePrediction(const std::string& text) {
  std::stringstream ss(text);
  homing::HomingPrediction p;
  char comma = 0;
  if (!(ss >> p.home_angle >> comma >> p.compass) || comma != ',' || !(ss >> std::ws).eof() ||
      !std::isfinite(p.home_angle) || !std::isfinite(p.compass))
    throw InputError("command line", "--predict", "expected HOME,COMPASS in radians, e.g. 2.9,-0.1");
  return p;
}

// The match table as a picture: α to the right (column 0 = α 0), ψ downwards (row 0 = ψ 0),
// cell brightness from the smallest (black) to the largest (white) match value; cells not
// searched in blue, the best hypothesis in red.
void WriteMap(const homing::MinWarpResult& r, const std::string& path) {
  const int cell = std::max(1, 288 / std::max(r.steps_alpha, r.steps_psi));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : r.table)
    if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  io::Canvas canvas(r.steps_alpha * cell, r.steps_psi * cell);
  for (int p = 0; p < r.steps_psi; ++p) {
    for (int k = 0; k < r.steps_alpha; ++k) {
      const double v = r.table[size_t(p) * r.steps_alpha + k];
      io::Rgb c{60, 90, 200};
      if (!std::isnan(v)) {
        const auto g = static_cast<uint8_t>(std::lround(hi > lo ? 255.0 * (v - lo) / (hi - lo) : 0.0));
        c = {g, g, g};
      }
      if (p == r.psi_index && k == r.alpha_index) c = {230, 30, 30};
      for (int y = 0; y < cell; ++y)
        for (int x = 0; x < cell; ++x) canvas.SetPixel(k * cell + x, p * cell + y, c);
    }
  }
  canvas.SavePng(path);
}

void Run(const HomeFlags& f) {
  AppConfig config = LoadAppConfig(f.common);
  const homing::MinWarpOptions& o = config.minwarp;
  const Panorama snapshot = io::ReadPanorama(f.snapshot);
  const Panorama current = io::ReadPanorama(f.current);
  homing::CheckMinWarpInput(snapshot, current, o, f.snapshot + " and " + f.current);
  std::optional<homing::HomingPrediction> prediction;
  if (!f.prediction.empty()) prediction = ParsePrediction(f.prediction);

  const homing::ScalePlaneStack stack = homing::BuildScalePlanes(snapshot, current, o);
  const homing::MinWarpResult result = homing::MinWarp(stack, o, homing::MakeSearchWindow(o, prediction));
  // With the exchange refinement the final answer may come from the reverse search.
  const homing::HomingMeasurement m =
      o.exchange != "off" ? homing::MinWarpHome(snapshot, current, o, prediction, stack.geometry_ptr())
                 : homing::ToMeasurement(result);
  if (!f.map.empty()) WriteMap(result, f.map);

  if (f.json) {
    nlohmann::ordered_json j;
    j["snapshot"] = f.snapshot;
    j["current"] = f.current;
    j["width"] = snapshot.width;
    j["height"] = snapshot.height;
    j["home_angle"] = m.home_angle;
    j["compass"] = m.compass;
    j["match_value"] = m.match_value;
    j["alpha"] = result.alpha;
    j["psi"] = result.psi;
    j["search"] = prediction && o.search == "predicted" ? "predicted" : "full";
    if (!f.map.empty()) j["map"] = f.map;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("home_angle  %+.4f rad  (%+.1f deg)  direction toward the snapshot, current frame\n", m.home_angle,
                RadToDeg(m.home_angle));
    std::printf("compass     %+.4f rad  (%+.1f deg)  theta_snapshot - theta_current\n", m.compass,
                RadToDeg(m.compass));
    std::printf("match       %.6g  (sum of column distances J^2, eq. 2)\n", m.match_value);
    if (!f.map.empty()) std::printf("map         %s\n", f.map.c_str());
  }
}

}  // namespace

void RegisterHomeCommand(CLI::App& app) {
  auto f = std::make_shared<HomeFlags>();
  CLI::App* cmd = app.add_subcommand(
      "home", "Min-warping (paper §2) on two panoramic images: home angle, compass and match value");
  cmd->footer(
      "Images: 8-bit grey panoramas, column c at azimuth c*360/W deg counter-clockwise from the heading, "
      "1 deg per row, bottom row at the horizon (DESIGN.md §3). Angles in radians, counter-clockwise. "
      "Options: section minwarp (see `meander config --dump`), e.g. --set minwarp.search=full.");
  cmd->add_option("snapshot", f->snapshot, "Snapshot (reference) panorama")->required();
  cmd->add_option("current", f->current, "Current panorama")->required();
  cmd->add_flag("--json", f->json, "Print one JSON object");
  cmd->add_option("--map", f->map,
                  "Write the (alpha, psi) match table as a PNG: alpha to the right, psi downwards, dark = good, "
                  "red = best, blue = not searched");
  cmd->add_option("--predict", f->prediction,
                  "HOME,COMPASS [rad]: predicted result; with minwarp.search=predicted only a window around it "
                  "is searched");
  AddConfigFlags(cmd, f->common);
  cmd->callback([f]() { Run(*f); });
}

}  // namespace meander::app
