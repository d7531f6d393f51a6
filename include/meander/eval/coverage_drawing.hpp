#pragma once
// The coverage picture (issue 5, like the paper's Fig. 18 right): the plan, cleaned floor shaded
// by how often it was passed, cleanable floor that was missed in a warning colour, the true path
// (each part in its own colour, transit dashed grey), the dock. And the count map as a ROS-style
// raw PGM + YAML.

#include <string>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/eval/coverage.hpp"
#include "meander/eval/map_error.hpp"
#include "meander/io/canvas.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/apartment_cleaner.hpp"
#include "meander/planner/coverage_plan.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

// A stretch of the path driven in one mode: part >= 0 = cleaning that part, else one of these.
constexpr int kTransitStretch = -1;  // transit between parts, home
constexpr int kSweepStretch = -2;    // sweeping up what the parts left
constexpr int kEdgeStretch = -3;     // the edge pass along the walls
struct PathStretch {
  int part = -1;
  std::vector<Pose2> poses;
};

struct CoverageDrawOptions {
  double px_per_metre = 0.0;  // 0 = the plan drawing's default
  double robot_radius = 0.165;
  double robot_height = 0.10;
  std::string title;          // a line of text at the top-left (e.g. "coverage 97.1 %")
};

io::Canvas DrawCoverage(const world::FloorPlan& plan, const CleanableFloor& floor,
                        const occupancy::PortCoverage& cleaned, const std::vector<PathStretch>& path,
                        const CoverageDrawOptions& options = {});

// The passes per cell, clamped to 255, as `mode: raw` PGM + YAML (yaml_path ends in .yaml).
void WriteCoverageCountMap(const occupancy::PortCoverage& cleaned, const std::string& yaml_path);

// The robot's own occupancy map (free tinted blue, occupied dark red; unknown untouched) and its
// estimated path (blue) over the true plan, with the true path thin grey for comparison.
io::Canvas DrawBelief(const world::FloorPlan& plan, const occupancy::OccupancyGrid2D& belief,
                      const std::vector<Pose2>& estimated_path, const std::vector<PathStretch>& true_path,
                      const CoverageDrawOptions& options = {});

// One planner decision (`meander clean --decisions DIR`): the robot's occupancy and its belief of
// what it cleaned over the true plan, the candidates' predicted parts (the best few, by score),
// the chosen one bold with its transit path, and the estimated pose.
io::Canvas DrawDecision(const world::FloorPlan& plan, const planner::DecisionSnapshot& decision,
                        int candidates_shown, const CoverageDrawOptions& options = {});

// A coverage plan (planner/coverage_plan) over the true plan: its rooms tinted, each cell's lanes
// in the cell's colour, the tour as grey dashes from one cell's last lane to the next one's first
// (numbered in tour order), first lanes no map node borders in red.
io::Canvas DrawCoveragePlan(const world::FloorPlan& plan, const planner::CoveragePlan& coverage_plan,
                            const CoverageDrawOptions& options = {});

// The robot's occupancy map against the plan (eval/map_error): true obstacle boundary found
// (green) and missed (red), the robot's occupied cells near a true obstacle (dark blue) and far
// from every one (magenta: walls drawn where there are none, doubled walls).
io::Canvas DrawMapError(const world::FloorPlan& plan, const occupancy::OccupancyGrid2D& belief,
                        const MapErrorReport& report, const CoverageDrawOptions& options = {});

// Distinct colour of part k (cycled).
io::Rgb PartColour(int part);

}  // namespace meander::eval
