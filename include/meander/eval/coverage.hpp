#pragma once
// Coverage accounting (DESIGN.md §5), world side: what the floor really saw.
//  - Cleanable floor: free cells within w_port/2 of a robot-centre position that is collision-free
//    (robot disk) and connected to the dock.
//  - Cleaned floor: the suction port swept between consecutive TRUE poses covers the cell's centre
//    (occupancy::PortCoverage, the same code the robot uses on its estimated poses).
//  - Coverage = |cleaned ∩ cleanable| / |cleanable|; repeated = share of those cleaned cells
//    covered in two or more separate passes.
// Everything is on the plan's own grid, so cells compare one to one.

#include <cstdint>
#include <optional>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

struct CoverageOptions {
  double port_width = 0.3;     // [m] suction port (DESIGN.md §5: 0.3 m = the lane distance)
  double robot_radius = 0.165;  // [m] body (paper §5.1)
  double robot_height = 0.10;   // [m] furniture reaching below this blocks the body (§5.1)
  // [m] Reported apart (not a change of the cleanable floor): the cleanable floor reachable only
  // through gaps the body passes with less than this to spare each side, between chair legs, say
  // (0.34 m for a 0.33 m body). 0: not computed.
  double tight_margin = 0.02;
};

occupancy::GridGeometry ToOccupancyGeometry(const world::GridGeometry& g);

struct CleanableFloor {
  occupancy::GridGeometry geometry;
  std::vector<uint8_t> centre_reachable;  // collision-free robot centre, connected to the dock
  std::vector<uint8_t> cleanable;
  std::vector<float> obstacle_distance;  // [m] cell centre to the nearest blocking cell's centre
  size_t cleanable_cells = 0;
  double cleanable_m2 = 0.0;
  // Cleanable, but not within port_width/2 + tight_margin of a centre reachable by a body
  // tight_margin wider: behind a gap with less than tight_margin to spare (a subset of cleanable).
  std::vector<uint8_t> behind_tight_gap;
  double behind_tight_gap_m2 = 0.0;
  bool dock_reachable = false;  // false: the dock itself is not a collision-free centre
};

// The clearance of a cell centre to a blocking cell is taken to the blocking cell's square
// (centre distance less half a cell), which is exact along walls and errs by under a third of a
// cell at diagonal corners. A dock a little too close to a wall starts the flood fill from the
// nearest collision-free centre within 0.1 m.
CleanableFloor ComputeCleanableFloor(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& options);

struct CoverageReport {
  double coverage = 0.0;        // cleaned ∩ cleanable / cleanable, 0..1
  double repeated = 0.0;        // share of cleaned ∩ cleanable cells with >= 2 passes, 0..1
  double cleanable_m2 = 0.0;
  double cleaned_m2 = 0.0;      // cleaned ∩ cleanable
  double cleaned_outside_m2 = 0.0;  // cleaned but not cleanable (0 for collision-free true poses)
  double missed_m2 = 0.0;       // cleanable, never cleaned
  // Of missed_m2, the floor within kEdgeBand of an obstacle (a body hugging walls and furniture
  // gets it; lanes and paths at a planning margin do not) and the rest (open floor missed).
  double missed_edge_m2 = 0.0;
  // Cleanable floor behind gaps with less than CoverageOptions::tight_margin to spare, and the part
  // of missed_m2 that lies there.
  double behind_tight_gap_m2 = 0.0;
  double missed_tight_m2 = 0.0;
};

constexpr double kEdgeBand = 0.1;  // [m] from the obstacle's square

CoverageReport EvaluateCoverage(const CleanableFloor& floor, const occupancy::PortCoverage& cleaned);

// A dock for a plan without one (issue 5): a collision-free pose beside a wall, heading along it,
// in the largest connected free region; deterministic (the candidate nearest the region's
// centroid, ties by cell index), beside a straight wall (the same clearance 0.3 m ahead and
// behind) where there is one, so that the side beams see the wall the edge pass starts from.
// The body keeps wall_gap [m] from the wall. nullopt when no collision-free position exists.
std::optional<Pose2> ChooseDock(const world::FloorPlan& plan, const CoverageOptions& options, double wall_gap = 0.05);

}  // namespace meander::eval
