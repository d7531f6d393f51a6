#pragma once
// Where the path went, and what each kind of motion cleaned on its own (world side, true poses).
// Repeated coverage (DESIGN.md §5) comes from the parts' own lane ends, from parts overlapping
// one another, from transits over cleaned floor and from the edge pass and sweeps re-running
// bands the parts already swept; this splits the path so that a user comparing strategies sees
// which of these it is.

#include <map>
#include <string>
#include <vector>

#include "meander/eval/coverage.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/io/canvas.hpp"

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

// Coverage as if the port cleaned on every motion but the transits (a robot that switches its
// suction off on the way): what the transits add to coverage, and the least repeated coverage a
// cheaper choice of transit paths could reach with the same parts, sweeps and edge pass.
CoverageReport CoverageWithoutTransit(const CleanableFloor& floor, const std::vector<PathStretch>& path,
                                      double port_width);

// The breakdown as a picture (motion.png): a bar per motion for its path, the transit split by
// purpose, and a bar per motion for the floor it alone swept (the repeated share darker) against
// the cleanable floor.
io::Canvas DrawMotionBreakdown(const std::vector<MotionShare>& by_motion,
                               const std::map<std::string, double>& transit_by_purpose_m, double cleanable_m2,
                               const std::string& title);

}  // namespace meander::eval
