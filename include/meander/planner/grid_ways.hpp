#pragma once
// Ways over a grid of allowed robot-centre positions (8-connected, no corner cutting): Dijkstra
// from one cell to all (or to one), the way back as waypoints pulled straight where the straight
// stretch is allowed and no dearer, and straight-stretch tests. A metre costs 1, or with a weight
// 1 + weight x the share of the port's square around it cleaned exactly once (the floor the port
// would make repeated). Pure data and searches, on any mask: the evaluation's ideal run
// (eval/ideal_coverage) runs it on the true floor, the cleaner's cell tour on its belief.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"

namespace meander::planner {

class GridWays {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  static constexpr size_t kNoCell = std::numeric_limits<size_t>::max();

  // free: 1 where the centre may be (geometry.size() entries; kept by reference). weight: the
  // extra cost of a metre over floor cleaned once (0: lengths only).
  GridWays(const occupancy::GridGeometry& geometry, const std::vector<uint8_t>& free, double port_width, double weight);

  // The per-cell cost from the passes so far (call before each search that should see them).
  void Update(const occupancy::PortCoverage& cleaned);
  // Dijkstra from `from`; stops early once `target` is settled (kNoCell: every cell).
  void Search(size_t from, size_t target = kNoCell);
  // Cost from the last search's origin [m, weighted]; kUnreachable if none.
  double Dist(size_t i) const { return dist_[i]; }
  // Waypoints from the search's origin (at position p0) to cell `goal`: the cells back along the
  // search tree, pulled straight wherever the straight stretch is free and no dearer.
  std::vector<Eigen::Vector2d> Way(const Eigen::Vector2d& p0, size_t goal) const;
  // True when the straight stretch a-b runs over allowed centres and costs at most max_cost.
  bool Straight(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_cost = kUnreachable) const;
  // The allowed cell nearest to p within radius [m], kNoCell if none.
  size_t NearestFree(const Eigen::Vector2d& p, double radius) const;
  // The allowed cell at p, else the nearest within two cells, else kNoCell.
  size_t CellAt(const Eigen::Vector2d& p) const;

 private:
  bool Free(int c, int r) const;

  const occupancy::GridGeometry& g_;
  const std::vector<uint8_t>& free_;
  int half_;
  double weight_;
  std::vector<double> dist_;
  std::vector<size_t> parent_;
  std::vector<double> cost_;
};

}  // namespace meander::planner
