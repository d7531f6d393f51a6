#include "meander/planner/retrace.hpp"

namespace meander::planner {

RetracePath RetraceTrail(const std::vector<Pose2>& path, const std::vector<RetraceSpan>& spans, double length) {
  RetracePath back;
  if (path.empty()) return back;
  const Eigen::Vector2d here = path.back().position();
  back.points.push_back(here);
  back.to = path.size() - 1;
  bool left = false;
  double len = 0.0;
  auto span = spans.rbegin();
  for (size_t i = path.size(); i-- > 0 && len < length;) {
    while (span != spans.rend() && span->first > i) ++span;
    if (span != spans.rend() && i < span->end) {
      i = span->to + 1;  // the loop's decrement lands on span->to: on from where that retrace ended
      continue;
    }
    const Eigen::Vector2d p = path[i].position();
    left = left || (p - here).norm() >= 0.1;
    if (!left || (p - back.points.back()).norm() < 0.05) continue;
    len += (p - back.points.back()).norm();
    back.points.push_back(p);
    back.to = i;
  }
  return back;
}

}  // namespace meander::planner
