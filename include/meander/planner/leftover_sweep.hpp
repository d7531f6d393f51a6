#pragma once
// Sweeping up what the meander parts left (issue 5: coverage of the cleanable floor). Meander
// lanes keep a lane distance from each other and from their border, so the floor along walls
// and furniture, in corners, in passages narrower than a lane and among table legs stays
// uncleaned when no further part fits. Robot vacuums finish with an edge/spot pass; this is ours,
// planned on the robot's OWN maps only:
//
//   targets  = belief cells known free, not yet cleaned by the robot's own account, not near an
//              abandoned place;
//   stations = belief cells whose centre is a valid body position with `margin` clearance to the
//              nearest non-free square (exact, not the transit checker's cell-diagonal bound, so
//              the body may hug a wall);
//   a station cleans the targets within `reach` of it (the port's half width: a turn on the spot
//   sweeps that disk, a straight drive the band it spans).
//
// The path is a greedy walk over stations: step to the 8-neighbour that cleans the most targets
// (ties: straight on), and when no neighbour cleans any, the shortest station path (Dijkstra,
// at most `max_approach`) to the nearest station that cleans at least `min_station_cells`. It
// ends after `max_length` or when nothing is left in reach. The first station is the nearest
// along stations from the robot, or, when none is left there (or no station lies within
// seed_radius of the robot), the nearest by straight line anywhere (approach_m > max_approach:
// the caller gets there by a transit). A pure function:
// same maps, same path.

#include <vector>

#include <Eigen/Core>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/footprint_checker.hpp"

namespace meander::planner {

struct LeftoverSweepOptions {
  double margin = 0.01;          // [m] body clearance to the nearest non-free belief square
  double reach = 0.15;           // [m] half the port width (DESIGN.md §5: 0.3 m port)
  // Targets within edge_band of a cell seen occupied are cleaned from reach + edge_reach: the
  // follower hugs walls the side beams see (ApartmentCleanerOptions::hug_edges).
  double edge_band = 0.1;        // [m]
  double edge_reach = 0.1;       // [m] (0: plan for the port's reach only)
  double max_length = 12.0;      // [m] a sweep path is at most this long (the planner decides again after it)
  double max_approach = 1.0;     // [m] longest station path between two cleaning stretches in one sweep
  int min_station_cells = 3;     // a station worth driving to cleans at least this many target cells' worth
  double min_gain = 0.03;        // [m^2] a sweep cleaning less is not worth planning
  double exclusion_radius = 0.03;  // [m] targets this near an abandoned target are no targets
  double seed_radius = 0.9;      // [m] the walk starts at a station this near the robot (0.3 m first)
  int max_starts = 200;          // starts tried (nearest first) for a sweep worth min_gain

  template <class V>
  void Visit(V& v) {
    v("margin", margin, -0.05, 0.5, "body clearance of sweep stations to non-free belief squares [m] (0.01)");
    v("reach", reach, 0.01, 1.0, "floor a sweep station cleans, from its centre [m] (half the 0.3 m port: 0.15)");
    v("edge_band", edge_band, 0.0, 1.0, "targets this near a cell seen occupied are edge targets [m] (0.1)");
    v("edge_reach", edge_reach, 0.0, 0.5, "edge targets count from this far beyond the port's reach (hugging) [m] (0.1)");
    v("max_length", max_length, 0.5, 1000.0, "longest sweep path before the planner decides again [m] (12)");
    v("max_approach", max_approach, 0.1, 100.0, "longest drive between cleaning stretches within one sweep [m] (1)");
    v("min_station_cells", min_station_cells, 1, 10000, "target cells a station must clean to be driven to (3)");
    v("min_gain", min_gain, 0.0, 100.0, "a sweep cleaning less than this is not planned [m^2] (0.03)");
    v("seed_radius", seed_radius, 0.3, 10.0, "the sweep starts from a station at most this far from the robot [m] (0.9)");
    v("max_starts", max_starts, 1, 100000, "starts tried, nearest first, for a sweep worth min_gain (200)");
    v("exclusion_radius", exclusion_radius, 0.0, 5.0, "targets this near an abandoned target are left [m] (0.03)");
  }
};

struct SweepPlan {
  // Station centres from the first cleaning station on (the way there is a transit's business).
  std::vector<Eigen::Vector2d> path;
  // Station path from the station nearest the robot to path.front() (corners only); empty when
  // the first station lies where stations do not lead (a transit's business).
  std::vector<Eigen::Vector2d> approach;
  // Centres of the target cells the path should clean (by the disk model): the caller abandons
  // those still uncleaned afterwards, so that floor no body reaches does not draw sweep after sweep.
  std::vector<Eigen::Vector2d> targets;
  double gain_m2 = 0.0;    // target floor the path cleans, by the disk model
  double length_m = 0.0;   // along path
  double approach_m = 0.0;  // station path from `from` to path.front() (+inf: none; 0: from is a station)
  // False: no station lies within seed_radius of `from`; the plan starts at the nearest
  // worthwhile station anywhere (approach_m > max_approach: by a transit).
  bool from_near_station = true;
  bool ok() const { return !path.empty(); }
};

// Of the four quarters of the belief cell (side `cell`) centred at `centre`, how many the
// cleaned map has not swept (sampled at the quarters' centres). The robot's cleaned map is finer
// than the planning grid, so that the last centimetres along walls show as uncleaned.
int UncleanedQuarters(const occupancy::PortCoverage& cleaned, const Eigen::Vector2d& centre, double cell);

// belief: the planning grid (contacts already marked occupied by the caller); checker over it;
// cleaned: the robot's belief of what it cleaned; from: the estimated position; abandoned:
// targets left alone (earlier sweeps planned them and did not clean them).
SweepPlan PlanLeftoverSweep(const occupancy::OccupancyGrid2D& belief, const FootprintChecker& checker,
                            const occupancy::PortCoverage& cleaned, const Eigen::Vector2d& from,
                            const std::vector<Eigen::Vector2d>& abandoned, const LeftoverSweepOptions& options);

}  // namespace meander::planner
