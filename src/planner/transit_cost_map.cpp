#include "meander/planner/transit_cost_map.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace meander::planner {

TransitCostMap::TransitCostMap(const FootprintChecker& checker, const Eigen::Vector2d& start, double margin,
                               double near_radius)
    : checker_(checker), near_radius_(near_radius) {
  const auto& g = checker.geometry();
  const float inf = std::numeric_limits<float>::infinity();
  cost_.assign(g.size(), inf);
  std::vector<uint8_t> valid(g.size(), 0);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) valid[g.Index(c, r)] = checker.IsValid(g.CellCenter(c, r), margin);
  using Item = std::pair<float, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  int sc = 0, sr = 0;
  g.CellOf(start.x(), start.y(), &sc, &sr);
  const int k = int(std::ceil(near_radius / g.resolution));
  for (int r = sr - k; r <= sr + k; ++r)
    for (int c = sc - k; c <= sc + k; ++c) {
      if (!g.Contains(c, r) || !valid[g.Index(c, r)]) continue;
      const float d = float((g.CellCenter(c, r) - start).norm());
      if (d > near_radius) continue;
      cost_[g.Index(c, r)] = d;
      open.push({d, g.Index(c, r)});
    }
  const float res = float(g.resolution), diag = float(std::sqrt(2.0) * g.resolution);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > cost_[i]) continue;
    const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dr && !dc) continue;
        const int nc = c + dc, nr = r + dr;
        if (!g.Contains(nc, nr)) continue;
        const size_t j = g.Index(nc, nr);
        if (!valid[j]) continue;
        // A diagonal step needs both side cells, so the path never cuts a blocked corner.
        if (dr && dc && (!valid[g.Index(c + dc, r)] || !valid[g.Index(c, r + dr)])) continue;
        const float nd = d + (dr && dc ? diag : res);
        if (nd < cost_[j]) {
          cost_[j] = nd;
          open.push({nd, j});
        }
      }
  }
}

double TransitCostMap::CostTo(const Eigen::Vector2d& p) const {
  const auto& g = checker_.geometry();
  int pc = 0, pr = 0;
  g.CellOf(p.x(), p.y(), &pc, &pr);
  const int k = int(std::ceil(near_radius_ / g.resolution));
  double best = std::numeric_limits<double>::infinity();
  for (int r = pr - k; r <= pr + k; ++r)
    for (int c = pc - k; c <= pc + k; ++c) {
      if (!g.Contains(c, r)) continue;
      const float v = cost_[g.Index(c, r)];
      if (!std::isfinite(v)) continue;
      const double d = (g.CellCenter(c, r) - p).norm();
      if (d <= near_radius_) best = std::min(best, double(v) + d);
    }
  return best;
}

}  // namespace meander::planner
