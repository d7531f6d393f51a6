#include "meander/planner/exploration_goal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "meander/core/angles.hpp"
#include "meander/occupancy/summed_area.hpp"

namespace meander::planner {

std::optional<Eigen::Vector2d> ChooseExplorationGoal(const occupancy::OccupancyGrid2D& belief,
                                                     const Eigen::Vector2d& from,
                                                     const std::vector<Eigen::Vector2d>& earlier,
                                                     const std::function<bool(const Eigen::Vector2d&)>& fits,
                                                     const std::function<double(const Eigen::Vector2d&)>& cost_to,
                                                     const ExplorationGoalOptions& o) {
  const occupancy::GridGeometry& g = belief.geometry;
  // An unknown cell lies in a narrow gap when, along one of 4 lines through it, cells seen
  // occupied lie on both sides less than the opening width apart: a gap a beam left in a wall, in
  // a piece of furniture's edge. Only one side occupied is a wall beside open floor, no gap.
  const double half = 0.5 * o.min_opening;
  const Eigen::Vector2d lines[4] = {{1.0, 0.0}, {0.0, 1.0}, {std::sqrt(0.5), std::sqrt(0.5)}, {std::sqrt(0.5), -std::sqrt(0.5)}};
  const auto occupied_within = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& dir) {
    for (double s = g.resolution; s <= half + 0.5 * g.resolution + 1e-9; s += g.resolution)
      if (belief.AtPoint(q + s * dir) == occupancy::CellState::kOccupied) return true;
    return false;
  };
  const auto opens = [&](const Eigen::Vector2d& q) {
    if (o.min_opening <= 0.0) return true;
    for (const Eigen::Vector2d& d : lines)
      if (occupied_within(q, d) && occupied_within(q, -d)) return false;
    return true;
  };

  // Unknown regions wide enough to open up floor (min_unknown_width): a cell is "wide" when the
  // square of that side centred on it is all unknown; a region is wide when one of its cells is.
  // Regions are labelled on demand, each cell at most once: a search stops at its first wide cell,
  // and everything it reached is of a wide region.
  const int half_side = int(std::floor(0.5 * o.min_unknown_width / g.resolution));
  const auto is_unknown = [&](int c, int r) {
    return g.Contains(c, r) && belief.cells[g.Index(c, r)] == occupancy::CellState::kUnknown;
  };
  std::optional<occupancy::SummedArea> unknown;  // built at the first unknown cell a ray meets
  std::vector<int8_t> region;                     // per cell: 0 not yet labelled, 1 narrow, 2 wide
  std::vector<size_t> queue;
  const auto wide_cell = [&](int c, int r) {
    const int c0 = c - half_side, r0 = r - half_side, c1 = c + half_side + 1, r1 = r + half_side + 1;
    if (c0 < 0 || r0 < 0 || c1 > g.width || r1 > g.height) return false;
    return unknown->Count(c0, r0, c1, r1) == (c1 - c0) * (r1 - r0);
  };
  const auto wide_region = [&](const Eigen::Vector2d& q) {
    if (o.min_unknown_width <= 0.0) return true;
    if (!unknown) {
      unknown.emplace(g, is_unknown);
      region.assign(g.size(), 0);
    }
    int qc = 0, qr = 0;
    g.CellOf(q.x(), q.y(), &qc, &qr);
    if (!is_unknown(qc, qr)) return false;
    if (region[g.Index(qc, qr)] != 0) return region[g.Index(qc, qr)] == 2;
    queue.assign(1, g.Index(qc, qr));
    region[queue[0]] = 1;
    bool wide = false;
    for (size_t head = 0; head < queue.size() && !wide; ++head) {
      const int c = int(queue[head] % size_t(g.width)), r = int(queue[head] / size_t(g.width));
      wide = wide_cell(c, r);
      const int nc[4] = {c + 1, c - 1, c, c}, nr[4] = {r, r, r + 1, r - 1};
      for (int k = 0; k < 4 && !wide; ++k) {
        if (!is_unknown(nc[k], nr[k])) continue;
        const size_t idx = g.Index(nc[k], nr[k]);
        if (region[idx] == 2) wide = true;
        if (region[idx] != 0 || !opens(g.CellCenter(nc[k], nr[k]))) continue;
        region[idx] = 1;
        queue.push_back(idx);
      }
    }
    if (wide)
      for (size_t idx : queue) region[idx] = 2;
    return wide;
  };

  std::optional<Eigen::Vector2d> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const int stride = std::max(1, int(std::lround(o.spacing / g.resolution)));
  for (int r = 0; r < g.height; r += stride)
    for (int c = 0; c < g.width; c += stride) {
      if (belief.cells[g.Index(c, r)] != occupancy::CellState::kFree) continue;
      const Eigen::Vector2d p = g.CellCenter(c, r);
      if ((p - from).norm() < o.reach || !fits(p)) continue;
      const bool seen_before = std::any_of(earlier.begin(), earlier.end(),
                                           [&](const Eigen::Vector2d& e) { return (e - p).norm() < o.reach; });
      if (seen_before) continue;
      // Unknown floor within reach in one of 8 directions, with nothing seen occupied before it:
      // unknown cells behind a wall (outside the apartment, inside furniture) open up nothing.
      bool frontier = false;
      for (int k = 0; k < 8 && !frontier; ++k) {
        const Eigen::Vector2d dir(std::cos(k * kPi / 4), std::sin(k * kPi / 4));
        // Half-cell steps, each cell checked at the first step into it: a ray along a 45-degree
        // wall the beams drew as cells touching at their corners enters the cell beyond near such
        // a corner, where the opening test below sees both cells.
        int pc = c, pr = r;
        for (double s = 0.5 * g.resolution; s <= o.reach + 1e-9; s += 0.5 * g.resolution) {
          const Eigen::Vector2d q = p + s * dir;
          int qc = 0, qr = 0;
          g.CellOf(q.x(), q.y(), &qc, &qr);
          if (qc == pc && qr == pr) continue;
          pc = qc;
          pr = qr;
          const occupancy::CellState st = belief.At(qc, qr);
          if (st == occupancy::CellState::kOccupied) break;
          // A gap narrower than the opening on the way, seen free or not (a beam's end rounded
          // into the cell behind a wall marks the wall's cell free): the body cannot pass it.
          if (!opens(q)) break;
          if (st == occupancy::CellState::kUnknown) {
            frontier = wide_region(q);
            break;
          }
        }
      }
      if (!frontier) continue;
      const double cost = cost_to(p);
      if (cost < best_cost) {
        best_cost = cost;
        best = p;
      }
    }
  return best;
}

}  // namespace meander::planner
