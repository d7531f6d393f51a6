#include "meander/eval/localization_trace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "meander/eval/coverage_drawing.hpp"

namespace meander::eval {
namespace {

std::string Number(double v, const char* format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

const char* MotionName(int stretch) {
  switch (stretch) {
    case kTransitStretch: return "transit";
    case kSweepStretch: return "sweep";
    case kEdgeStretch: return "edge";
    default: return "part";
  }
}

// The light background of a motion: the part's own colour (as in coverage.png), greys otherwise.
io::Rgb BandColour(int stretch) {
  io::Rgb c = stretch == kTransitStretch ? io::Rgb{150, 150, 150}
              : stretch == kSweepStretch ? io::Rgb{60, 20, 90}
              : stretch == kEdgeStretch  ? io::Rgb{0, 70, 110}
                                         : PartColour(stretch);
  auto light = [](unsigned char v) { return static_cast<unsigned char>(255 - (255 - v) * 0.22); };
  return {light(c.r), light(c.g), light(c.b)};
}

// One panel: y(t) over the motion bands, a dashed reference line at `reference` (if > 0).
void DrawPanel(io::Canvas& canvas, int left, int top, int width, int height, const std::string& title,
               const std::vector<LocalizationSample>& trace, double (*value)(const LocalizationSample&),
               double y_floor, double y_ceiling, double reference) {
  const int H = canvas.height();
  auto P = [&](double col, double row) { return Eigen::Vector2d(col, H - row); };  // y up
  const double t_end = std::max(trace.back().time_s, 1.0) / 60.0;
  double y_max = y_floor;
  for (const auto& s : trace) y_max = std::max(y_max, value(s));
  const double y_top = std::min(io::RoundAxisLimit(1.05 * y_max), y_ceiling);  // the curve's peak below the frame
  auto X = [&](double t_s) { return left + t_s / 60.0 / t_end * width; };
  auto Y = [&](double y) { return top + height - std::min(y, y_top) / y_top * height; };
  for (size_t i = 0; i < trace.size();) {
    size_t j = i;
    while (j + 1 < trace.size() && trace[j + 1].stretch == trace[i].stretch) ++j;
    const double t1 = j + 1 < trace.size() ? trace[j + 1].time_s : trace[j].time_s;
    canvas.FillRect(P(X(trace[i].time_s), top + height), P(std::max(X(t1), X(trace[i].time_s) + 1.0), top),
                    BandColour(trace[i].stretch));
    i = j + 1;
  }
  const io::Rgb black{0, 0, 0}, grey{120, 120, 120};
  for (int k = 0; k <= 4; ++k) {
    const double y = y_top * k / 4;
    canvas.Line(P(left - 4, Y(y)), P(left, Y(y)), black, 1);
    canvas.TextPx(left - 50, int(Y(y)) + 4, Number(y, "%.3g"), black, 0.38, 1);
  }
  const double t_step = io::RoundAxisLimit(t_end / 10.0);
  for (double t = 0.0; t <= t_end + 1e-9; t += t_step) {
    canvas.Line(P(X(60 * t), top + height), P(X(60 * t), top + height + 5), black, 1);
    canvas.TextPx(int(X(60 * t)) - 10, top + height + 19, Number(t, "%.0f"), black, 0.38, 1);
  }
  if (reference > 0.0 && reference < y_top)
    canvas.DashedLine(P(left, Y(reference)), P(left + width, Y(reference)), {214, 39, 40}, 1);
  std::vector<Eigen::Vector2d> line;
  line.reserve(trace.size());
  for (const auto& s : trace) line.push_back(P(X(s.time_s), Y(value(s))));
  canvas.Polyline(line, black, 1);
  canvas.Line(P(left, top), P(left, top + height), grey, 1);
  canvas.Line(P(left, top + height), P(left + width, top + height), grey, 1);
  canvas.Line(P(left + width, top), P(left + width, top + height), grey, 1);
  canvas.Line(P(left, top), P(left + width, top), grey, 1);
  canvas.TextPx(left, top - 8, title, black, 0.45, 1);
}

}  // namespace

LocalizationSummary SummarizeLocalization(const std::vector<LocalizationSample>& trace) {
  LocalizationSummary s;
  if (trace.empty()) return s;
  size_t lost = 0, heading_lost = 0;
  for (const LocalizationSample& x : trace) {
    s.mean_position_error_m += x.PositionError();
    s.max_position_error_m = std::max(s.max_position_error_m, x.PositionError());
    s.max_abs_heading_error_rad = std::max(s.max_abs_heading_error_rad, std::abs(x.HeadingError()));
    if (x.PositionError() > kLostPositionError) {
      if (lost++ == 0) s.first_lost_time_s = x.time_s;
    }
    if (std::abs(x.HeadingError()) > kLostHeadingError) {
      if (heading_lost++ == 0) s.first_heading_lost_time_s = x.time_s;
    }
  }
  s.mean_position_error_m /= double(trace.size());
  s.lost_share = double(lost) / double(trace.size());
  s.heading_lost_share = double(heading_lost) / double(trace.size());
  return s;
}

std::string LocalizationCsv(const std::vector<LocalizationSample>& trace) {
  std::ostringstream os;
  os << "time_s,position_error_m,heading_error_rad,motion,part,true_x,true_y,true_theta,est_x,est_y,est_theta\n";
  for (const LocalizationSample& s : trace) {
    os << Number(s.time_s, "%.1f") << ',' << Number(s.PositionError(), "%.4f") << ','
       << Number(s.HeadingError(), "%.4f") << ',' << MotionName(s.stretch) << ',' << (s.stretch >= 0 ? s.stretch : -1);
    for (const Pose2* p : {&s.truth, &s.estimate})
      os << ',' << Number(p->x, "%.4f") << ',' << Number(p->y, "%.4f") << ',' << Number(p->theta, "%.4f");
    os << '\n';
  }
  return os.str();
}

io::Canvas DrawLocalizationError(const std::vector<LocalizationSample>& trace, const std::string& title) {
  if (trace.empty()) throw std::invalid_argument("DrawLocalizationError: the trace is empty");
  const int width = 1200, height = 660, left = 64, panel_w = width - left - 24, panel_h = 230;
  io::Canvas canvas(width, height);
  canvas.TextPx(8, 20, title, {0, 0, 0}, 0.5, 1);
  DrawPanel(canvas, left, 64, panel_w, panel_h,
            "position error |estimate - truth| [m]; dashed: " + Number(kLostPositionError, "%.1f") +
                " m, the lane distance",
            trace, [](const LocalizationSample& s) { return s.PositionError(); }, 0.5,
            std::numeric_limits<double>::infinity(), kLostPositionError);
  DrawPanel(canvas, left, 64 + panel_h + 62, panel_w, panel_h, "heading error |estimate - truth| [rad]", trace,
            [](const LocalizationSample& s) { return std::abs(s.HeadingError()); }, 0.2,
            3.2, 0.0);  // |error| <= pi
  // Legend of the motion bands, and the time axis.
  const int row = height - 16;
  int col = left;
  const int H = canvas.height();
  for (int stretch : {0, 1, 2, kTransitStretch, kSweepStretch, kEdgeStretch}) {
    canvas.FillRect({double(col), double(H - row)}, {double(col + 18), double(H - row + 12)}, BandColour(stretch));
    col += 22;
    if (stretch == 0 || stretch == 1) continue;  // three part colours side by side, one label
    const std::string label = stretch >= 0 ? "parts (their colours in coverage.png)" : MotionName(stretch);
    canvas.TextPx(col, row, label, {0, 0, 0}, 0.4, 1);
    col += 12 + 8 * int(label.size());
  }
  canvas.TextPx(width - 260, row, "simulated time [min]", {0, 0, 0}, 0.42, 1);
  return canvas;
}

}  // namespace meander::eval
