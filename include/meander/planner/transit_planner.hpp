#pragma once
// Transit paths between meander parts and home to the dock (paper §10.1: "a shortest path is
// planned from the current location to the starting point of the first lane"), planned with OMPL
// on the robot's belief map. STYLE.md's OMPL split: the space (R², the belief grid's extent), what
// is valid (FootprintChecker: the inflated body over known-free cells), how to search
// (RRT-Connect), when to stop (an injected predicate plus an iteration budget) and how it ended
// (TransitStatus — an approximate path is never a solution).
//
// Determinism: OMPL's process-wide RNG::setSeed is NOT used (it can be set only once per process
// and silently fails afterwards). Instead every random source of the query is seeded locally from
// the seed passed to Plan(): our own state sampler draws from meander::Rng, and the planner's and
// the path simplifier's OMPL RNG instances get RNG::setLocalSeed(). Nearest-neighbour search is
// linear (GNAT picks its pivots with an unseeded RNG). The termination predicate counts planner
// iterations, so the same seed and belief give the same path on every machine and every load.
//
// Start and goal may sit closer to obstacles than the transit margin allows (a lane ends 0.3 m
// before a wall, §4.1): then the planner connects them by a straight segment, valid with the
// smaller end margin, to the nearest point that has the full margin, and plans between those.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <ostream>
#include <vector>

#include "meander/planner/footprint_checker.hpp"

namespace meander::planner {

struct TransitPlannerOptions {
  double margin = 0.04;          // [m] inflation of the body for transit (beyond its radius)
  double end_margin = 0.0;       // [m] inflation allowed on the straight segment to the goal
  // [m] inflation allowed on the straight segment from the start: negative, because the robot IS
  // there — a belief obstacle under its own estimated disk is the estimate's error, not a wall.
  double start_margin = -0.06;
  double end_search_radius = 0.4;  // [m] how far to look for a full-margin point near start/goal
  int max_iterations = 20000;    // planner iterations (budget; deterministic, unlike a time limit)
  double range = 0.5;            // [m] RRT-Connect's extension step
  bool simplify = true;          // shortcut and reduce vertices (OMPL PathSimplifier)
  // Once RRT-Connect has found a path, the belief grid's shortest path (A* over the same
  // validity) simplified the same way replaces it when shorter (RRT-Connect still decides
  // whether there is a way at all). Off: measured with min-warping over 10 seeds (session 17),
  // paths 9-16 % shorter, 5-27 min less simulated time and 0-3.8 points less repeated coverage,
  // but 28 of 30 runs docked (apartment_a seed 2 lost its edge pass, 82.7 %; family seed 7 ended
  // 1.6 m off) against 30 of 30.
  bool grid_guide = false;
  // With a repeat share field passed to Plan() (OncePassedShare: the floor a port there would
  // sweep a second time), a metre of path costs 1 + repeat_weight x that share. RRT-Connect (or
  // the straight segment) still decides whether there is a way; the belief grid's cheapest path
  // by that cost (A* over the same validity), shortened only where a straight segment costs no
  // more, replaces it when it is cheaper. 0: off, paths by length alone. Measured (session 24,
  // min-warping, seeds 1-5): 2 -> repeated coverage -1.0 / +1.3 / -2.2 points (studio /
  // apartment_a / family), 5 -> -2.2 / +0.1 / -1.4, coverage within a point, 15 and 14 of 15
  // docked, up to a quarter more collisions (grid paths run at the margin). Small, because by the
  // middle of a run most floor has two passes already and a transit's ends lie on floor a part
  // has just cleaned once: without the transits at all, repeated coverage would still be 64-68 %.
  double repeat_weight = 0.0;
  // ... and floor not cleaned yet weighs the same (a pass now repeats the part's pass later).
  bool repeat_uncleaned = false;

  template <class V>
  void Visit(V& v) {
    v("margin", margin, 0.0, 0.5, "inflation of the robot disk for transit paths [m] (0.04)");
    v("end_margin", end_margin, 0.0, 0.5, "inflation allowed on the straight segment to the goal [m] (0)");
    v("start_margin", start_margin, -0.15, 0.5, "inflation allowed on the straight segment from the start [m] (-0.06)");
    v("end_search_radius", end_search_radius, 0.0, 2.0, "search radius for a full-margin point near start/goal [m] (0.4)");
    v("max_iterations", max_iterations, 10, 10000000, "RRT-Connect iteration budget per query (20000)");
    v("range", range, 0.02, 10.0, "RRT-Connect extension step [m] (0.5)");
    v("simplify", simplify, "simplify the path (shortcuts, vertex reduction)");
    v("grid_guide", grid_guide, "take the belief grid's shortest path, simplified, when shorter than RRT-Connect's (off)");
    v("repeat_uncleaned", repeat_uncleaned, "with repeat_weight, floor not cleaned yet weighs like floor cleaned once (off)");
    v("repeat_weight", repeat_weight, 0.0, 100.0, "extra cost per metre of transit over floor the robot believes cleaned once, which the port would sweep again (0: off, by length alone)");
  }
};

enum class TransitStatus {
  kExact,         // a path from start to goal, every point valid
  kInvalidStart,  // start not valid even with the end margin, or no full-margin point near it
  kInvalidGoal,   // the same for the goal
  kNoSolution,    // budget exhausted or stopped without an exact solution (approximate = failure)
  kInvalidPath,   // OMPL returned a path our own dense check rejects (should not happen)
};
const char* ToString(TransitStatus s);
inline std::ostream& operator<<(std::ostream& os, TransitStatus s) { return os << ToString(s); }

struct TransitResult {
  TransitStatus status = TransitStatus::kNoSolution;
  std::vector<Eigen::Vector2d> path;  // start ... goal, empty unless kExact
  double length = 0.0;                // [m]
  int iterations = 0;                 // planner iterations used

  bool ok() const { return status == TransitStatus::kExact; }
};

class TransitPlanner {
 public:
  explicit TransitPlanner(const TransitPlannerOptions& options = {});

  // Plans on the checker's belief. stop (optional) is polled every iteration in addition to the
  // iteration budget; seed seeds every random source of this query. repeat_share (optional, one
  // value in [0, 1] per cell of the checker's grid) weighs the path with options().repeat_weight.
  TransitResult Plan(const FootprintChecker& checker, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     uint32_t seed, const std::function<bool()>& stop = {},
                     const std::vector<float>* repeat_share = nullptr) const;

  const TransitPlannerOptions& options() const { return options_; }

 private:
  TransitPlannerOptions options_;
};

double PathLength(const std::vector<Eigen::Vector2d>& path);
// [m] the path's length weighed by 1 + weight x share (per cell of geometry, sampled every half
// cell; points outside the grid count as share 0).
double WeightedPathCost(const std::vector<Eigen::Vector2d>& path, const occupancy::GridGeometry& geometry,
                        const std::vector<float>& share, double weight);

}  // namespace meander::planner
