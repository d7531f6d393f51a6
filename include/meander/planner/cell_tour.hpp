#pragma once
// The order in which to clean boustrophedon cells (planner/boustrophedon_cells), and the corner
// each is entered at (which fixes where it is left): a tour from a start to an end over the
// cells' shortest ways on a grid of allowed centres (planner/grid_ways), planned before anything
// is cleaned (planner/mode_tour). Cells without lanes, and cells the start has no way to, are
// left out. The evaluation's ideal run and the cleaner's cell tour share it.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "meander/planner/boustrophedon_cells.hpp"
#include "meander/planner/grid_ways.hpp"

namespace meander::planner {

struct CellTour {
  std::vector<std::pair<size_t, int>> steps;  // (cell index, entry corner 0-3 as DrivenLanes takes it)
  double length_m = 0.0;                      // the ways between cells, start to end
  double greedy_length_m = 0.0;               // the nearest-first order's, before the tour's moves
};

// A start or end off the allowed centres counts from the nearest allowed one within 0.5 m.
// progress(0..1) after each search (may be empty). entry_cost(cell, corner) [m] (may be empty):
// added to every way into that cell at that corner. The ways' search state is overwritten.
CellTour PlanCellTour(GridWays& ways, const std::vector<BoustrophedonCell>& cells, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& end, const std::function<void(double)>& progress = {},
                      const std::function<double(size_t cell, int corner)>& entry_cost = {});

}  // namespace meander::planner
