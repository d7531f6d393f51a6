// Min-warping accuracy against the true geometry (issue 4): seeded pose pairs in a floor plan,
// both views rendered by the world's panoramic renderer, the estimate compared with the true
// home vector and compass. Writes per-pair CSV, a Markdown table of median and 90th-percentile
// errors per separation bin and variant, and figures of error against separation and against
// the distance to the nearest obstacle.
//
//   min_warp_accuracy --plan floorplans/paper_texture_room.yaml --height 60 --pairs 300
//       --seed 1 --out runs/minwarp_accuracy/texture60      (one command line)
//
// World side and robot side meet only here: the truth picks the poses and scores the result;
// min-warping sees the two images only (and, for the "predicted" variant, a prediction made
// from the truth plus von Mises noise of σ = 0.2 rad, standing in for the filter's estimates).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/core/random.hpp"
#include "meander/homing/min_warp.hpp"
#include "meander/homing/min_warp_homing.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/io/canvas.hpp"
#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"
#include "meander/world/panoramic_renderer.hpp"

namespace {

using namespace meander;

struct Variant {
  std::string name;
  homing::MinWarpOptions options;
  bool predicted = false;
};

std::vector<Variant> MakeVariants(const std::string& list) {
  std::vector<Variant> out;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    Variant v{name, {}, false};
    v.options.search = "full";
    if (name == "full") {
    } else if (name == "predicted") {
      v.options.search = "predicted";
      v.predicted = true;
    } else if (name == "subpixel") {
      v.options.subpixel = true;
    } else if (name == "exchange") {
      v.options.exchange = "better";
    } else if (name == "average") {
      v.options.exchange = "average";
    } else if (name == "tangent") {
      v.options.elevation_model = "tangent";
    } else if (name == "all") {
      v.options.subpixel = true;
      v.options.exchange = "average";
      v.options.elevation_model = "tangent";
    } else {
      throw InputError("command line", "--variants", "unknown variant '" + name +
                                                         "' (full, predicted, subpixel, exchange, average, tangent, all)");
    }
    out.push_back(v);
  }
  return out;
}

// Distance from (x, y) to the nearest cell that blocks the robot's body, searched up to `limit`.
double Clearance(const world::FloorPlan& plan, double x, double y, double limit, double body_height) {
  const auto& g = plan.grid;
  int c0, r0;
  if (!g.CellOf(x, y, &c0, &r0)) return 0.0;
  const int n = static_cast<int>(std::ceil(limit / g.resolution));
  double best = limit;
  for (int dr = -n; dr <= n; ++dr)
    for (int dc = -n; dc <= n; ++dc) {
      const int c = c0 + dc, r = r0 + dr;
      if (!g.Contains(c, r)) {
        best = std::min(best, std::hypot(dc, dr) * g.resolution);
        continue;
      }
      if (plan.BlocksBelow(g.Index(c, r), body_height)) {
        const auto p = g.CellCenter(c, r);
        best = std::min(best, std::max(0.0, std::hypot(p.x() - x, p.y() - y) - 0.5 * g.resolution));
      }
    }
  return best;
}

// True when the straight segment between the positions is free at camera height.
bool LineOfSight(const world::FloorPlan& plan, double x0, double y0, double x1, double y1, double z) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(len / (0.5 * plan.grid.resolution)));
  for (int i = 0; i <= steps; ++i) {
    const double t = double(i) / steps;
    int c, r;
    if (!plan.grid.CellOf(x0 + t * (x1 - x0), y0 + t * (y1 - y0), &c, &r)) return false;
    if (plan.BlocksAtHeight(plan.grid.Index(c, r), z)) return false;
  }
  return true;
}

struct PairRecord {
  int index = 0;
  Pose2 snapshot, current;
  double separation = 0.0, clearance = 0.0;
  double true_home = 0.0, true_compass = 0.0;
};

struct Outcome {
  double home = 0.0, compass = 0.0, match = 0.0, err_home = 0.0, err_compass = 0.0, ms = 0.0;
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// A scatter plot with axes, per-bin medians as a line, saved as PNG.
void ScatterPlot(const std::string& path, const std::string& title, const std::string& xlabel,
                 const std::vector<double>& xs, const std::vector<double>& ys, double x_max, double y_max,
                 const std::vector<double>& bin_edges) {
  const int W = 640, H = 400, L = 60, R = 20, T = 30, B = 50;
  io::Canvas c(W, H);
  auto px = [&](double x, double y) {
    return Eigen::Vector2d(L + (W - L - R) * std::clamp(x / x_max, 0.0, 1.0),
                           B + (H - T - B) * std::clamp(y / y_max, 0.0, 1.0));
  };
  const io::Rgb axis{0, 0, 0}, grid{220, 220, 220}, dot{40, 90, 200}, med{220, 40, 40};
  for (int k = 0; k <= 5; ++k) {
    const double y = y_max * k / 5;
    c.Line(px(0, y), px(x_max, y), grid);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", y);
    c.TextPx(5, H - static_cast<int>(px(0, y).y()) + 4, buf, axis);
  }
  for (int k = 0; k <= 5; ++k) {
    const double x = x_max * k / 5;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    c.TextPx(static_cast<int>(px(x, 0).x()) - 12, H - B + 18, buf, axis);
  }
  c.Line(px(0, 0), px(x_max, 0), axis);
  c.Line(px(0, 0), px(0, y_max), axis);
  for (size_t i = 0; i < xs.size(); ++i) {
    const auto p = px(xs[i], ys[i]);
    c.FillRect(p - Eigen::Vector2d(1, 1), p + Eigen::Vector2d(1, 1), dot);
  }
  std::vector<Eigen::Vector2d> line;
  for (size_t b = 0; b + 1 < bin_edges.size(); ++b) {
    std::vector<double> in;
    for (size_t i = 0; i < xs.size(); ++i)
      if (xs[i] >= bin_edges[b] && xs[i] < bin_edges[b + 1]) in.push_back(ys[i]);
    if (!in.empty()) line.push_back(px(0.5 * (bin_edges[b] + bin_edges[b + 1]), Quantile(in, 0.5)));
  }
  if (line.size() > 1) c.Polyline(line, med, 2);
  c.TextPx(L, 18, title + "   (red: median per bin)", axis, 0.45);
  c.TextPx(W / 2 - 60, H - 10, xlabel, axis);
  c.SavePng(path);
}

int Run(int argc, char** argv) {
  CLI::App app{"Min-warping accuracy on rendered views against the true geometry (issue 4)"};
  std::string plan_path, out, variants_list = "full,predicted,subpixel,exchange,tangent";
  int pairs = 200, height = 30, width = 360;
  uint64_t seed = 1;
  double min_sep = 0.1, max_sep = 1.5, min_clearance = 0.2;
  bool low_pass = false;
  app.add_option("--plan", plan_path, "Floor plan (YAML)")->required();
  app.add_option("--out", out, "Output prefix: <out>.csv, <out>.md, <out>_*.png")->required();
  app.add_option("--pairs", pairs, "Number of pose pairs")->check(CLI::Range(1, 100000));
  app.add_option("--height", height, "Image rows (360 x height)")->check(CLI::Range(1, 89));
  app.add_option("--width", width, "Image columns")->check(CLI::Range(72, 3600));
  app.add_option("--seed", seed, "Seed of the pose pairs");
  app.add_option("--min-separation", min_sep, "[m]");
  app.add_option("--max-separation", max_sep, "[m]");
  app.add_option("--min-clearance", min_clearance, "Both positions at least this far from obstacles [m]");
  app.add_flag("--low-pass", low_pass, "Gaussian low-pass on the views (§5.5)");
  app.add_option("--variants", variants_list, "Comma-separated: full,predicted,subpixel,exchange,tangent,all");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const std::vector<Variant> variants = MakeVariants(variants_list);
  const world::FloorPlan plan = world::LoadFloorPlan(plan_path);
  world::RendererOptions ro;
  ro.width = width;
  ro.height = height;
  ro.low_pass = low_pass;
  const world::PanoramicRenderer renderer(plan, ro);

  Rng rng = Rng::ForPurpose(seed, "minwarp-accuracy-pairs");
  Rng pred_rng = Rng::ForPurpose(seed, "minwarp-accuracy-prediction");
  const auto& g = plan.grid;
  std::vector<PairRecord> records;
  int attempts = 0;
  while (static_cast<int>(records.size()) < pairs) {
    if (++attempts > pairs * 10000) throw InputError(plan_path, "free space", "cannot place the pose pairs");
    PairRecord p;
    p.snapshot = Pose2(rng.Uniform(g.origin_x, g.x_max()), rng.Uniform(g.origin_y, g.y_max()), rng.Uniform(-kPi, kPi));
    p.separation = rng.Uniform(min_sep, max_sep);
    const double dir = rng.Uniform(-kPi, kPi);
    p.current = Pose2(p.snapshot.x + p.separation * std::cos(dir), p.snapshot.y + p.separation * std::sin(dir),
                      rng.Uniform(-kPi, kPi));
    const double cs = Clearance(plan, p.snapshot.x, p.snapshot.y, 1.0, 0.1);
    const double cc = Clearance(plan, p.current.x, p.current.y, 1.0, 0.1);
    if (cs < min_clearance || cc < min_clearance) continue;
    if (!LineOfSight(plan, p.snapshot.x, p.snapshot.y, p.current.x, p.current.y, ro.camera_height)) continue;
    p.clearance = std::min(cs, cc);
    p.index = static_cast<int>(records.size());
    p.true_home = WrapAngle(std::atan2(p.snapshot.y - p.current.y, p.snapshot.x - p.current.x) - p.current.theta);
    p.true_compass = WrapAngle(p.snapshot.theta - p.current.theta);
    records.push_back(p);
  }

  std::map<std::string, std::vector<Outcome>> outcomes;
  std::string csv = "pair,variant,separation,clearance,true_home,true_compass,home,compass,err_home,err_compass,match,ms\n";
  std::vector<std::unique_ptr<homing::MinWarpHoming>> methods;
  for (const Variant& v : variants) methods.push_back(std::make_unique<homing::MinWarpHoming>(v.options));
  for (const PairRecord& p : records) {
    const homing::View s{2 * p.index, 0.0, std::make_shared<Panorama>(renderer.Render(p.snapshot))};
    const homing::View c{2 * p.index + 1, 0.0, std::make_shared<Panorama>(renderer.Render(p.current))};
    const homing::HomingPrediction pred{WrapAngle(p.true_home + pred_rng.VonMises(0.0, 1.0 / (0.2 * 0.2))),
                                        WrapAngle(p.true_compass + pred_rng.VonMises(0.0, 1.0 / (0.2 * 0.2)))};
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      const Variant& v = variants[vi];
      const auto t0 = std::chrono::steady_clock::now();
      const homing::HomingMeasurement m =
          methods[vi]->Home(s, c, v.predicted ? std::optional(pred) : std::nullopt);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      Outcome o{m.home_angle, m.compass, m.match_value, std::abs(AngleDiff(m.home_angle, p.true_home)),
                std::abs(AngleDiff(m.compass, p.true_compass)), ms};
      outcomes[v.name].push_back(o);
      char line[512];
      std::snprintf(line, sizeof line, "%d,%s,%.4f,%.4f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.6g,%.3f\n", p.index,
                    v.name.c_str(), p.separation, p.clearance, p.true_home, p.true_compass, o.home, o.compass,
                    o.err_home, o.err_compass, o.match, o.ms);
      csv += line;
    }
    if ((p.index + 1) % 50 == 0) std::fprintf(stderr, "  %d / %d pairs\n", p.index + 1, pairs);
  }
  io::WriteFileAtomic(out + ".csv", csv);

  const std::vector<double> edges = {0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.5};
  std::string md;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Plan `%s`, %dx%d views%s, %d pairs (seed %llu), separations %.2f-%.2f m, clearance >= %.2f m, "
                "line of sight. Errors in rad: median / 90th percentile.\n\n",
                plan_path.c_str(), width, height, low_pass ? " (low-pass)" : "", pairs,
                static_cast<unsigned long long>(seed), min_sep, max_sep, min_clearance);
  md += buf;
  md += "| variant | separation [m] | pairs | home median | home p90 | compass median | compass p90 |\n";
  md += "|---|---|---|---|---|---|---|\n";
  for (const Variant& v : variants) {
    const auto& os = outcomes[v.name];
    auto row = [&](double lo, double hi, const std::string& label) {
      std::vector<double> eh, ec;
      for (size_t i = 0; i < records.size(); ++i)
        if (records[i].separation >= lo && records[i].separation < hi) {
          eh.push_back(os[i].err_home);
          ec.push_back(os[i].err_compass);
        }
      std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.3f | %.3f | %.3f | %.3f |\n", v.name.c_str(), label.c_str(),
                    eh.size(), Quantile(eh, 0.5), Quantile(eh, 0.9), Quantile(ec, 0.5), Quantile(ec, 0.9));
      md += buf;
    };
    for (size_t b = 0; b + 1 < edges.size(); ++b) {
      char label[64];
      std::snprintf(label, sizeof label, "%.1f-%.1f", edges[b], edges[b + 1]);
      row(edges[b], edges[b + 1] + (b + 2 == edges.size() ? 1e-9 : 0.0), label);
    }
    row(0.2, 0.6, "**0.2-0.6**");
    double ms = 0.0;
    for (const auto& o : os) ms += o.ms;
    std::snprintf(buf, sizeof buf, "| %s | mean time per pair | | %.2f ms | | | |\n", v.name.c_str(), ms / os.size());
    md += buf;
  }
  io::WriteFileAtomic(out + ".md", md);
  std::fputs(md.c_str(), stdout);

  // Figures of the first variant (and the others' error vs separation).
  for (const Variant& v : variants) {
    std::vector<double> sep, clr, eh, ec;
    for (size_t i = 0; i < records.size(); ++i) {
      sep.push_back(records[i].separation);
      clr.push_back(records[i].clearance);
      eh.push_back(outcomes[v.name][i].err_home);
      ec.push_back(outcomes[v.name][i].err_compass);
    }
    ScatterPlot(out + "_" + v.name + "_home_vs_separation.png", plan.name + " " + v.name + ": home-vector error [rad]",
                "separation [m]", sep, eh, max_sep, 1.0, edges);
    ScatterPlot(out + "_" + v.name + "_compass_vs_separation.png", plan.name + " " + v.name + ": compass error [rad]",
                "separation [m]", sep, ec, max_sep, 0.5, edges);
    if (&v == &variants.front()) {
      const std::vector<double> cedges = {0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0};
      ScatterPlot(out + "_" + v.name + "_home_vs_clearance.png",
                  plan.name + " " + v.name + ": home-vector error [rad] vs wall distance", "clearance [m]", clr, eh,
                  1.0, 1.0, cedges);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const meander::InputError& e) {
    std::fprintf(stderr, "min_warp_accuracy: error: %s\n", e.what());
    return 2;
  }
}
