#include "meander/planner/part_ranking.hpp"

#include <algorithm>
#include <cmath>

namespace meander::planner {

std::vector<RankedCandidate> RankCandidates(const std::vector<PartCandidate>& candidates,
                                            const TransitCostMap& costs, const PartObjective& objective) {
  std::vector<RankedCandidate> out;
  for (const PartCandidate& c : candidates) {
    if (!objective.Worthwhile(c)) continue;
    const double t = costs.CostTo(c.start.position());
    if (!std::isfinite(t)) continue;
    out.push_back({c, t, objective.Score(c, t)});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const RankedCandidate& a, const RankedCandidate& b) { return a.score > b.score; });
  return out;
}

void PutRobotsRoomFirst(std::vector<RankedCandidate>& ranked, const RoomMap& rooms, const Eigen::Vector2d& robot) {
  const int here = rooms.RoomAt(robot);
  if (here < 0) return;
  std::stable_partition(ranked.begin(), ranked.end(), [&](const RankedCandidate& r) {
    return rooms.RoomAt(r.candidate.start.position()) == here;
  });
}

}  // namespace meander::planner
