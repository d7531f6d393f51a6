#include "meander/planner/loop_correction.hpp"

#include <algorithm>
#include <cmath>

namespace meander::planner {

std::vector<Pose2> SpreadLoopCorrection(const std::vector<Pose2>& path, size_t closing, const Pose2& target,
                                        double half_axle) {
  if (path.empty()) return {};
  closing = std::min(closing, path.size() - 1);
  // Wheel travel of each step up to the closing pose: its share of the correction.
  std::vector<double> travel(closing + 1, 0.0);
  double total = 0.0;
  for (size_t i = 1; i <= closing; ++i) {
    const Pose2 step = path[i - 1].inverse() * path[i];
    travel[i] = std::hypot(step.x, step.y) + half_axle * std::abs(step.theta);
    total += travel[i];
  }
  std::vector<Pose2> out(path.size());
  if (total <= 0.0) {
    // Nothing travelled before the closing pose: the whole correction is one rigid move.
    const Pose2 move = target * path[closing].inverse();
    for (size_t i = 0; i < path.size(); ++i) out[i] = move * path[i];
    return out;
  }
  out[0] = path[0];
  // Headings: the step's own turn plus its share of the heading error; positions: the step's own
  // motion in the corrected frame of the pose before it.
  const double heading_error = AngleDiff(target.theta, path[closing].theta);
  double unwrapped = path[0].theta;
  for (size_t i = 1; i <= closing; ++i) {
    const Pose2 step = path[i - 1].inverse() * path[i];
    const double turn = heading_error * travel[i] / total;
    const double c = std::cos(unwrapped), s = std::sin(unwrapped);
    unwrapped += step.theta + turn;
    out[i] = Pose2(out[i - 1].x + c * step.x - s * step.y, out[i - 1].y + s * step.x + c * step.y, WrapAngle(unwrapped));
  }
  // The position still off at the closing pose, shared out by travel as well.
  const double ex = target.x - out[closing].x, ey = target.y - out[closing].y;
  double done = 0.0;
  for (size_t i = 1; i <= closing; ++i) {
    done += travel[i];
    out[i].x += ex * done / total;
    out[i].y += ey * done / total;
  }
  out[closing].theta = target.theta;
  // After the closing pose: rigidly with it.
  const Pose2 move = out[closing] * path[closing].inverse();
  for (size_t i = closing + 1; i < path.size(); ++i) out[i] = move * path[i];
  return out;
}

}  // namespace meander::planner
