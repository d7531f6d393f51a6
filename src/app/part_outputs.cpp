#include "part_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "meander/core/error.hpp"
#include "meander/homing/min_warp_homing.hpp"
#include "meander/world/floor_plan_drawing.hpp"

namespace meander::app {

eval::PartExperimentConfig MakePartExperimentConfig(const AppConfig& config, const world::FloorPlan& plan,
                                                    const std::optional<Pose2>& start) {
  if (config.filter.delay_steps >= config.filter.history_steps)
    throw InputError("configuration", "filter.delay_steps",
                     "must be below filter.history_steps (" + std::to_string(config.filter.history_steps) +
                         "): a delayed correction refers to a step still in the history (§3.6)");
  eval::PartExperimentConfig c;
  c.robot = config.robot;
  c.sim = config.sim;
  c.range = config.range;
  c.filter = config.filter;
  c.landmarks = config.landmarks;
  c.controller = config.control;
  c.part = config.part;
  if (start) {
    c.start = *start;
  } else if (plan.dock) {
    c.start = *plan.dock;
  } else {
    throw InputError(plan.source, "dock",
                     "the plan has no dock (start pose beside a wall); add one or pass --start x,y,theta");
  }
  return c;
}

bool HomingNeedsImages(const std::string& name) { return name == "minwarp"; }

eval::HomingFactory MakeHomingFactory(const std::string& name, const AppConfig& config, const std::string& field) {
  if (name == "noise") return eval::NoiseModelHomingFactory(config.homing_noise);
  if (name == "minwarp") {
    // Min-warping on the rendered views (paper §2, §5.5); one instance per run (not thread-safe).
    const homing::MinWarpOptions options = config.minwarp;
    return [options](const sim::CaptureLog&, uint64_t) -> std::unique_ptr<homing::HomingMethod> {
      return std::make_unique<homing::MinWarpHoming>(options);
    };
  }
  throw InputError("command line", field, "'" + name + "' is not a homing method; allowed: noise, minwarp");
}

std::unique_ptr<world::PanoramicRenderer> MakeRendererFor(const std::string& homing, const AppConfig& config,
                                                          const world::FloorPlan& plan, bool camera_anyway) {
  if (!HomingNeedsImages(homing) && !camera_anyway) return nullptr;
  world::RendererOptions options = config.renderer;
  options.camera_height = config.robot.camera_height;
  return std::make_unique<world::PanoramicRenderer>(plan, options);
}

std::string RegimeFromArgument(const std::string& arg, const std::string& field) {
  if (arg == "alternate") return "alternate";
  if (arg == "fb" || arg == "forward_backward") return "forward_backward";
  if (arg == "fbc" || arg == "forward_backward_closest") return "forward_backward_closest";
  throw InputError("command line", field,
                   "'" + arg + "' is not a landmark regime; allowed: alternate, fb (forward_backward), fbc "
                   "(forward_backward_closest)");
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += x, ++n;
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}

double StdDev(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) s += (x - m) * (x - m), ++n;
  return n > 1 ? std::sqrt(s / (n - 1)) : 0.0;  // sample standard deviation
}

namespace {

nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

using MeasureGetter = double (*)(const eval::LaneMeasures&);
const std::pair<const char*, MeasureGetter> kMeasures[] = {
    {"posdiff", [](const eval::LaneMeasures& m) { return m.posdiff; }},
    {"lanedev", [](const eval::LaneMeasures& m) { return m.lanedev; }},
    {"fitdev", [](const eval::LaneMeasures& m) { return m.fitdev; }},
    {"fitangdev", [](const eval::LaneMeasures& m) { return m.fitangdev; }},
    {"angdiff", [](const eval::LaneMeasures& m) { return m.angdiff; }},
};

std::string Fmt(double x) {
  if (!std::isfinite(x)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

nlohmann::json MeasuresJson(const std::vector<eval::PartRunResult>& runs) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, get] : kMeasures) {
    std::vector<double> v;
    nlohmann::json values = nlohmann::json::array();
    for (const auto& r : runs) {
      v.push_back(get(r.measures));
      values.push_back(Number(v.back()));
    }
    j[name] = {{"mean", Number(Mean(v))}, {"std", Number(StdDev(v))}, {"values", values}};
  }
  return j;
}

std::string MeasuresCsv(const std::vector<eval::PartRunResult>& runs, const std::string& prefix_header,
                        const std::string& prefix) {
  std::ostringstream os;
  os << prefix_header << "seed,posdiff,lanedev,fitdev,fitangdev,angdiff,lanes,nodes,cycles,collisions,end\n";
  for (const auto& r : runs) {
    os << prefix << r.seed;
    for (const auto& [name, get] : kMeasures) os << ',' << Fmt(get(r.measures));
    os << ',' << r.lanes << ',' << r.nodes.size() << ',' << r.cycles << ',' << r.collisions << ',' << r.end_reason
       << '\n';
  }
  return os.str();
}

io::Canvas DrawPartRuns(const world::FloorPlan& plan, const std::vector<eval::PartRunResult>& runs,
                        const PartPictureOptions& options) {
  world::PlanDrawOptions draw;
  // About 1400 px across, at most 200 px/m (the texture room: 200 px/m, 1 px = 5 mm).
  const double extent = std::max(plan.grid.x_max() - plan.grid.origin_x, plan.grid.y_max() - plan.grid.origin_y);
  draw.px_per_metre = std::min(200.0, 1400.0 / std::max(extent, 0.1));
  draw.legend = false;
  io::Canvas canvas = world::DrawFloorPlan(plan, draw);
  const io::Rgb palette[] = {{31, 119, 180}, {44, 160, 44}, {148, 103, 189}, {140, 86, 75}, {23, 190, 207},
                             {188, 189, 34}, {127, 127, 127}, {227, 119, 194}, {255, 127, 14}};
  auto pts = [](const std::vector<Pose2>& path) {
    std::vector<Eigen::Vector2d> p;
    p.reserve(path.size());
    for (const Pose2& q : path) p.push_back(q.position());
    return p;
  };
  const int n = std::min<int>(static_cast<int>(runs.size()), options.max_true_paths);
  for (int i = n - 1; i >= 0; --i) {
    if (i == options.detailed_run) continue;
    canvas.Polyline(pts(runs[static_cast<size_t>(i)].true_path), palette[i % 9], 1);
  }
  if (options.detailed_run >= 0 && options.detailed_run < static_cast<int>(runs.size())) {
    const eval::PartRunResult& r = runs[static_cast<size_t>(options.detailed_run)];
    if (options.clouds) {
      for (const eval::NodeRecord& node : r.nodes)
        for (const auto& p : node.cloud.particles()) canvas.Circle({p.x, p.y}, 0.004, {255, 170, 150}, 1, true);
    }
    canvas.Polyline(pts(r.true_path), {0, 0, 0}, 2);
    canvas.Polyline(pts(r.estimated_path), {214, 39, 40}, 2, /*dashed=*/true);
    for (const eval::NodeRecord& node : r.nodes) {
      const Eigen::Vector2d e = node.estimate.position(), t = node.truth.position();
      canvas.Line(e + Eigen::Vector2d(-0.012, -0.012), e + Eigen::Vector2d(0.012, 0.012), {214, 39, 40}, 1);
      canvas.Line(e + Eigen::Vector2d(-0.012, 0.012), e + Eigen::Vector2d(0.012, -0.012), {214, 39, 40}, 1);
      canvas.Circle(t, 0.008, {0, 0, 0}, 1, true);
    }
  }
  int row = 18;
  auto text = [&](const std::string& s, io::Rgb c) {
    canvas.TextPx(8, row, s, c, 0.45, 1);
    row += 18;
  };
  if (!options.title.empty()) text(options.title, {0, 0, 0});
  text("solid black: true path, dots: true node poses (run " + std::to_string(options.detailed_run) + ")", {0, 0, 0});
  text("dashed red: estimated path, crosses: node estimates", {214, 39, 40});
  if (n > 1) text("thin coloured: true paths of runs 1.." + std::to_string(n - 1), {31, 119, 180});
  return canvas;
}

std::string CloudSpreadCsv(const eval::PartRunResult& run) {
  std::ostringstream os;
  os << "step,lane,node,var_x,var_y,cov_xy,sd_x,sd_y,signed_sqrt_cov_xy,area\n";
  for (const eval::CloudSpread& s : run.spread) {
    const double signed_cov = std::copysign(std::sqrt(std::abs(s.cov_xy)), s.cov_xy);
    os << s.step << ',' << s.lane << ',' << (s.node ? 1 : 0) << ',' << Fmt(s.var_x) << ',' << Fmt(s.var_y) << ','
       << Fmt(s.cov_xy) << ',' << Fmt(std::sqrt(s.var_x)) << ',' << Fmt(std::sqrt(s.var_y)) << ',' << Fmt(signed_cov)
       << ',' << Fmt(s.area) << '\n';
  }
  return os.str();
}

namespace {

// One linear panel of y(step) series; y range [ymin, ymax] rounded outward; lane changes grey.
void DrawStepPanel(io::Canvas& canvas, int left, int top, int width, int height, const std::string& title,
                   const eval::PartRunResult& run, const std::vector<PlotSeries>& series, bool symmetric_floor) {
  const int H = canvas.height();
  auto P = [&](double px, double py_down) { return Eigen::Vector2d(px, H - py_down); };
  double ymax = 0.0, ymin = 0.0;
  for (const auto& s : series)
    for (double y : s.y)
      if (std::isfinite(y)) ymax = std::max(ymax, y), ymin = std::min(ymin, y);
  const double ytop = io::RoundAxisLimit(ymax);
  const double ybot = symmetric_floor && ymin < 0.0 ? -io::RoundAxisLimit(-ymin) : 0.0;
  const double xmax = std::max(1.0, static_cast<double>(run.spread.back().step));
  auto X = [&](double x) { return left + x / xmax * width; };
  auto Y = [&](double y) { return top + height - (y - ybot) / (ytop - ybot) * height; };
  const io::Rgb black{0, 0, 0}, grey{215, 215, 215};
  for (size_t i = 1; i < run.spread.size(); ++i)
    if (run.spread[i].lane != run.spread[i - 1].lane)
      canvas.Line(P(X(run.spread[i].step), top), P(X(run.spread[i].step), top + height), grey, 1);
  const double ystep = io::RoundAxisLimit((ytop - ybot) / 5.0);
  for (double y = std::ceil(ybot / ystep) * ystep; y <= ytop + 1e-9 * ystep; y += ystep) {
    canvas.Line(P(left - 4, Y(y)), P(left, Y(y)), black, 1);
    canvas.TextPx(left - 52, static_cast<int>(Y(y)) + 4, Fmt(y), black, 0.38, 1);
  }
  if (ybot < 0.0) canvas.Line(P(left, Y(0.0)), P(left + width, Y(0.0)), grey, 1);
  const double xstep = io::RoundAxisLimit(xmax / 8.0);
  for (double x = 0.0; x <= xmax + 1e-9; x += xstep) {
    canvas.Line(P(X(x), top + height), P(X(x), top + height + 5), black, 1);
    canvas.TextPx(static_cast<int>(X(x)) - 14, top + height + 20, Fmt(x), black, 0.38, 1);
  }
  canvas.Line(P(left, top), P(left, top + height), black, 1);
  canvas.Line(P(left, top + height), P(left + width, top + height), black, 1);
  canvas.Line(P(left + width, top), P(left + width, top + height), black, 1);
  canvas.Line(P(left, top), P(left + width, top), black, 1);
  canvas.TextPx(left, top - 10, title, black, 0.5, 1);
  int legend_col = left + width - 420;
  for (const auto& s : series) {
    std::vector<Eigen::Vector2d> line;
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) line.push_back(P(X(s.x[i]), Y(s.y[i])));
    canvas.Polyline(line, s.colour, 1);
    canvas.Line(P(legend_col, top - 14), P(legend_col + 20, top - 14), s.colour, 2);
    canvas.TextPx(legend_col + 24, top - 10, s.label, s.colour, 0.4, 1);
    legend_col += 140;
  }
}

}  // namespace

io::Canvas DrawCloudSpread(const eval::PartRunResult& run, const std::string& title) {
  if (run.spread.empty()) throw std::invalid_argument("DrawCloudSpread: the run has no cloud spread recorded");
  const int width = 1200, height = 640, left = 70, panel_w = width - left - 30, panel_h = 220;
  io::Canvas canvas(width, height);
  PlotSeries sx{"sd x", {31, 119, 180}, {}, {}}, sy{"sd y", {214, 39, 40}, {}, {}},
      sc{"sqrt|cov xy|, signed", {44, 160, 44}, {}, {}}, area{"ellipse area", {0, 0, 0}, {}, {}};
  for (const eval::CloudSpread& s : run.spread) {
    const double x = s.step;
    for (PlotSeries* p : {&sx, &sy, &sc, &area}) p->x.push_back(x);
    sx.y.push_back(1e3 * std::sqrt(s.var_x));
    sy.y.push_back(1e3 * std::sqrt(s.var_y));
    sc.y.push_back(1e3 * std::copysign(std::sqrt(std::abs(s.cov_xy)), s.cov_xy));
    area.y.push_back(1e4 * s.area);
  }
  canvas.TextPx(8, 20, title, {0, 0, 0}, 0.5, 1);
  DrawStepPanel(canvas, left, 60, panel_w, panel_h, "cloud (x, y) spread [mm] (Fig. 15)", run, {sx, sy, sc}, true);
  DrawStepPanel(canvas, left, 60 + panel_h + 70, panel_w, panel_h, "1-sigma ellipse area pi*sqrt(det) [cm^2]", run,
                {area}, false);
  canvas.TextPx(left + panel_w / 2 - 120, height - 20, "prediction step (0.1 s); grey: start of each lane", {0, 0, 0},
                0.45, 1);
  return canvas;
}

void DrawLogXPanel(io::Canvas& canvas, int left, int top, int width, int height, const std::string& title,
                   const std::string& y_label, const std::vector<PlotSeries>& series) {
  // Pixel canvas: primitives take (x, y) with y up, text takes (col, row) with row down.
  const int H = canvas.height();
  auto P = [&](double px, double py_down) { return Eigen::Vector2d(px, H - py_down); };
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymax = 0.0;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      if (std::isfinite(s.y[i])) ymax = std::max(ymax, s.y[i]);
    }
  if (!(xmax > xmin)) xmax = xmin * 10.0;
  const double ytop = io::RoundAxisLimit(ymax);  // a round upper limit for the linear y axis
  const double lx0 = std::log10(xmin), lx1 = std::log10(xmax);
  auto X = [&](double x) { return left + (std::log10(x) - lx0) / (lx1 - lx0) * width; };
  auto Y = [&](double y) { return top + height - y / ytop * height; };  // row, down
  const io::Rgb black{0, 0, 0}, grey{200, 200, 200};
  // Grid and ticks.
  for (int k = 0; k <= 5; ++k) {
    const double y = ytop * k / 5;
    canvas.Line(P(left, Y(y)), P(left + width, Y(y)), grey, 1);
    canvas.TextPx(left - 52, static_cast<int>(Y(y)) + 4, Fmt(y), black, 0.38, 1);
  }
  for (int e = static_cast<int>(std::floor(lx0)); e <= static_cast<int>(std::ceil(lx1)); ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double x = m * std::pow(10.0, e);
      if (x < xmin * 0.999 || x > xmax * 1.001) continue;
      canvas.Line(P(X(x), top), P(X(x), top + height), grey, 1);
      canvas.Line(P(X(x), top + height), P(X(x), top + height + 5), black, 1);
      canvas.TextPx(static_cast<int>(X(x)) - 16, top + height + 20, Fmt(x), black, 0.38, 1);
    }
  // Axes box, title, labels.
  canvas.Line(P(left, top), P(left, top + height), black, 1);
  canvas.Line(P(left, top + height), P(left + width, top + height), black, 1);
  canvas.Line(P(left + width, top), P(left + width, top + height), black, 1);
  canvas.Line(P(left, top), P(left + width, top), black, 1);
  canvas.TextPx(left + width / 2 - 40, top - 10, title, black, 0.55, 1);
  canvas.TextPx(left + width / 2 - 40, top + height + 40, "k_odo (log)", black, 0.45, 1);
  canvas.TextPx(left - 52, top - 10, y_label, black, 0.4, 1);
  // Series with markers, and a legend in the top-left corner.
  int legend_row = top + 18;
  for (const auto& s : series) {
    std::vector<Eigen::Vector2d> line;
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      line.push_back(P(X(s.x[i]), Y(s.y[i])));
      canvas.Circle(line.back(), 3.0, s.colour, 1, true);
    }
    canvas.Polyline(line, s.colour, 2);
    canvas.Line(P(left + 10, legend_row - 4), P(left + 34, legend_row - 4), s.colour, 2);
    canvas.TextPx(left + 40, legend_row, s.label, s.colour, 0.4, 1);
    legend_row += 16;
  }
}

}  // namespace meander::app
