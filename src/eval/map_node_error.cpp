#include "meander/eval/map_node_error.hpp"

#include <algorithm>
#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/eval/localization_trace.hpp"

namespace meander::eval {
namespace {

double NearestRank(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = size_t(std::ceil(q * double(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

MapNodeErrorSummary SummarizeMapNodeErrors(const std::vector<std::pair<Pose2, Pose2>>& estimate_truth) {
  MapNodeErrorSummary s;
  if (estimate_truth.empty()) return s;
  std::vector<double> position, heading;
  for (const auto& [estimate, truth] : estimate_truth) {
    position.push_back(estimate.DistanceTo(truth));
    heading.push_back(std::abs(AngleDiff(estimate.theta, truth.theta)));
  }
  s.nodes = int(position.size());
  for (double e : position) {
    s.mean_m += e;
    s.max_m = std::max(s.max_m, e);
    s.far_share += e > kLostPositionError ? 1.0 : 0.0;
  }
  s.mean_m /= double(s.nodes);
  s.far_share /= double(s.nodes);
  s.p95_m = NearestRank(position, 0.95);
  s.heading_p95_rad = NearestRank(heading, 0.95);
  return s;
}

}  // namespace meander::eval
