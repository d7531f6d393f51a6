#pragma once
// Where the path went, and what each kind of motion cleaned on its own (world side, true poses).
// Repeated coverage (DESIGN.md §5) comes from the parts' own lane ends, from parts overlapping
// one another, from transits over cleaned floor and from the edge pass and sweeps re-running
// bands the parts already swept; this splits the path so that a user comparing strategies sees
// which of these it is.

#include <string>
#include <vector>

#include "meander/eval/coverage.hpp"
#include "meander/eval/coverage_drawing.hpp"

namespace meander::eval {

struct MotionShare {
  std::string motion;      // "parts", "transit", "sweeps", "edge_pass"
  double length_m = 0.0;   // [m] true path driven in this motion
  double cleaned_m2 = 0.0; // [m^2] cleanable floor this motion alone swept
  double repeated = 0.0;   // [0, 1] share of that floor this motion alone swept in two or more passes
};

// One entry per motion, in the order above (a motion the run never used has length 0).
std::vector<MotionShare> CoverageByMotion(const CleanableFloor& floor, const std::vector<PathStretch>& path,
                                          double port_width);

}  // namespace meander::eval
