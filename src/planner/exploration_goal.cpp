#include "meander/planner/exploration_goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/core/angles.hpp"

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
        for (double s = g.resolution; s <= o.reach + 1e-9; s += g.resolution) {
          const Eigen::Vector2d q = p + s * dir;
          const occupancy::CellState st = belief.AtPoint(q);
          if (st == occupancy::CellState::kOccupied) break;
          if (st == occupancy::CellState::kUnknown) {
            frontier = opens(q);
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
