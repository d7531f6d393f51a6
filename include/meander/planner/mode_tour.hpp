#pragma once
// An order in which to visit items that can each be visited in one of several modes (a
// boustrophedon cell entered at one of its four corners, which fixes the corner it is left at),
// so that the sum of the transition costs is small: a start-to-first, item-to-item and
// last-to-end cost per pair of (item, mode). Nearest-neighbour construction, then 2-opt and
// Or-opt moves of the order, each order's best modes found exactly by dynamic programming
// (Viterbi over the modes). A heuristic, deterministic; pure.

#include <functional>
#include <vector>

namespace meander::planner {

struct ModeTourProblem {
  int items = 0;
  int modes = 1;
  std::function<double(int item, int mode)> start_cost;  // from the start into (item, mode)
  std::function<double(int from, int from_mode, int to, int to_mode)> cost;
  std::function<double(int item, int mode)> end_cost;    // from (item, mode) to the end
};

struct ModeTourOptions {
  // Order evaluations the improvement moves may spend (each costs items x modes^2): a budget,
  // not a time, so that the result does not depend on the machine.
  long max_evaluations = 300000;
};

struct ModeTourStep {
  int item = 0;
  int mode = 0;
};

struct ModeTour {
  std::vector<ModeTourStep> steps;  // every item once
  double cost = 0.0;
  double greedy_cost = 0.0;         // of the nearest-neighbour order before the moves
};

ModeTour SolveModeTour(const ModeTourProblem& problem, const ModeTourOptions& options = {});

}  // namespace meander::planner
