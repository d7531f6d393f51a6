#include "meander/planner/grid_ways.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "meander/occupancy/summed_area.hpp"

namespace meander::planner {

GridWays::GridWays(const occupancy::GridGeometry& g, const std::vector<uint8_t>& free, double port_width, double weight)
    : g_(g),
      free_(free),
      half_(std::max(0, int(std::lround(0.5 * port_width / g.resolution)))),
      weight_(weight),
      dist_(g.size(), kUnreachable),
      parent_(g.size(), kNoCell),
      cost_(g.size(), 1.0) {}

void GridWays::Update(const occupancy::PortCoverage& cleaned) {
  if (weight_ <= 0.0) return;
  const std::vector<uint16_t>& passes = cleaned.passes();
  const occupancy::SummedArea once(g_, [&](int c, int r) { return passes[g_.Index(c, r)] == 1; });
  for (int r = 0; r < g_.height; ++r) {
    for (int c = 0; c < g_.width; ++c) {
      const int c0 = std::max(0, c - half_), c1 = std::min(g_.width, c + half_ + 1);
      const int r0 = std::max(0, r - half_), r1 = std::min(g_.height, r + half_ + 1);
      const double share = double(once.Count(c0, r0, c1, r1)) / double((c1 - c0) * (r1 - r0));
      cost_[g_.Index(c, r)] = 1.0 + weight_ * share;
    }
  }
}

void GridWays::Search(size_t from, size_t target) {
  std::fill(dist_.begin(), dist_.end(), kUnreachable);
  std::fill(parent_.begin(), parent_.end(), kNoCell);
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist_[from] = 0.0;
  open.push({0.0, from});
  const double h = g_.resolution;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist_[i]) continue;
    if (i == target) break;
    const int c = int(i % size_t(g_.width)), r = int(i / size_t(g_.width));
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dc && !dr) continue;
        const int nc = c + dc, nr = r + dr;
        if (!Free(nc, nr)) continue;
        if (dc && dr && (!Free(c + dc, r) || !Free(c, r + dr))) continue;
        const size_t j = g_.Index(nc, nr);
        const double len = (dc && dr) ? h * std::sqrt(2.0) : h;
        const double nd = d + len * 0.5 * (cost_[i] + cost_[j]);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          parent_[j] = i;
          open.push({nd, j});
        }
      }
    }
  }
}

std::vector<Eigen::Vector2d> GridWays::Way(const Eigen::Vector2d& p0, size_t goal) const {
  std::vector<size_t> cells;
  for (size_t i = goal; i != kNoCell; i = parent_[i]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(cells.size());
  for (size_t i : cells) pts.push_back(g_.CellCenter(i));
  if (!pts.empty()) pts.front() = p0;
  std::vector<Eigen::Vector2d> way;
  size_t anchor = 0;
  while (anchor + 1 < pts.size()) {
    size_t next = anchor + 1;
    for (size_t k = anchor + 2; k < pts.size(); ++k) {
      const double along = dist_[cells[k]] - dist_[cells[anchor]];
      if (!Straight(pts[anchor], pts[k], along + 1e-9)) break;
      next = k;
    }
    way.push_back(pts[next]);
    anchor = next;
  }
  return way;
}

bool GridWays::Straight(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_cost) const {
  const double len = (b - a).norm();
  const int n = std::max(1, int(std::ceil(len / (0.5 * g_.resolution))));
  double cost = 0.0;
  for (int s = 0; s <= n; ++s) {
    const Eigen::Vector2d p = a + (b - a) * (double(s) / n);
    int c = 0, r = 0;
    g_.CellOf(p.x(), p.y(), &c, &r);
    if (!Free(c, r)) return false;
    if (s > 0) cost += len / n * cost_[g_.Index(c, r)];
    if (cost > max_cost) return false;
  }
  return true;
}

size_t GridWays::NearestFree(const Eigen::Vector2d& p, double radius) const {
  int c0 = 0, r0 = 0;
  g_.CellOf(p.x(), p.y(), &c0, &r0);
  const int k = int(std::ceil(radius / g_.resolution));
  size_t best = kNoCell;
  double best_d = kUnreachable;
  for (int r = r0 - k; r <= r0 + k; ++r) {
    for (int c = c0 - k; c <= c0 + k; ++c) {
      if (!Free(c, r)) continue;
      const double d = (g_.CellCenter(c, r) - p).squaredNorm();
      if (d < best_d) best_d = d, best = g_.Index(c, r);
    }
  }
  return best_d <= radius * radius ? best : kNoCell;
}

size_t GridWays::CellAt(const Eigen::Vector2d& p) const {
  int c = 0, r = 0;
  g_.CellOf(p.x(), p.y(), &c, &r);
  return Free(c, r) ? g_.Index(c, r) : NearestFree(p, 2.0 * g_.resolution);
}

bool GridWays::Free(int c, int r) const { return g_.Contains(c, r) && free_[g_.Index(c, r)] != 0; }

}  // namespace meander::planner
