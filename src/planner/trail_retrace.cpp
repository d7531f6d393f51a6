#include "meander/planner/trail_retrace.hpp"

namespace meander::planner {

std::vector<Eigen::Vector2d> RetraceTrail(const std::vector<Eigen::Vector2d>& trail, const RetraceOptions& o) {
  std::vector<Eigen::Vector2d> back;
  if (trail.empty()) return back;
  const Eigen::Vector2d here = trail.back();
  // The trail backwards, a point every `spacing`, beyond start_clear of its end.
  std::vector<Eigen::Vector2d> pts{here};
  bool left = false;
  for (auto it = trail.rbegin(); it != trail.rend(); ++it) {
    left = left || (*it - here).norm() >= o.start_clear;
    if (left && (*it - pts.back()).norm() >= o.spacing) pts.push_back(*it);
  }
  back.push_back(here);
  double len = 0.0;
  for (size_t i = 0; i + 1 < pts.size();) {
    const bool enough = len >= o.length && (back.back() - here).norm() >= o.reach;
    if (enough || len >= o.max_length) break;
    size_t j = i + 1;
    if (o.shortcut > 0.0) {
      // On at the oldest point near this one: the loop between them is cut.
      for (size_t k = pts.size() - 1; k > i + 1; --k)
        if ((pts[k] - pts[i]).norm() < o.shortcut) {
          j = k;
          break;
        }
    }
    len += (pts[j] - back.back()).norm();
    back.push_back(pts[j]);
    i = j;
  }
  return back;
}

}  // namespace meander::planner
