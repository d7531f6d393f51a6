#pragma once
// Boustrophedon cell decomposition (after Choset), on a grid of allowed robot-centre positions.
// Lanes lie on one set of parallel lines a lane distance apart over the whole floor, so that
// lanes of neighbouring cells meet edge to edge: every free interval on a line is a lane. A cell
// is a run of lanes on consecutive lines, each joined to the next by a straight step across
// (the lane switch); where the lanes split or merge (an obstacle begins or ends between lines),
// cells end and begin. Where the lines leave a strip of floor between a lane and an obstacle
// beside it (the floor is not a multiple of the lane distance wide), or miss a pocket between
// two lines altogether, an extra lane runs along the last free line there, in the cell of the
// lane beside it.
//
// A pure function over a mask, so the robot side can run it on its own belief as well as the
// evaluation on the true floor (eval/ideal_coverage).

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

struct BoustrophedonOptions {
  double lane_distance = 0.3;  // [m] between lanes (the port width: lanes meet edge to edge)
  // [m] a strip this wide or wider left between a lane and an obstacle beside it gets an extra
  // lane (narrower strips are left: a lane there would repeat almost all it sweeps).
  double edge_strip = 0.05;
  double edge_min_length = 0.1;  // [m] extra lanes shorter than this are left out

  template <class V>
  void Visit(V& v) {
    v("lane_distance", lane_distance, 0.05, 2.0, "distance between lanes [m] (the port width)");
    v("edge_strip", edge_strip, 0.0, 2.0,
      "a strip at least this wide between a lane and an obstacle beside it gets an extra lane [m]");
    v("edge_min_length", edge_min_length, 0.0, 10.0, "extra lanes shorter than this are left out [m]");
  }
};

// One lane: the robot centre runs from a to b (along the sweep direction; the caller alternates).
struct SweepLane {
  Eigen::Vector2d a, b;
  double offset = 0.0;  // [m] across the sweep direction (the line's position)
};

struct BoustrophedonCell {
  std::vector<SweepLane> lanes;  // in order across the cell (increasing offset)
  std::vector<int> neighbours;   // cells with a lane joined to one of this cell's across a line
};

// free: 1 where the robot centre may be (geometry.size() entries). direction [rad]: the lanes run
// along it. Cells in the order the sweep met them; deterministic.
std::vector<BoustrophedonCell> DecomposeBoustrophedon(const occupancy::GridGeometry& geometry,
                                                      const std::vector<uint8_t>& free, double direction,
                                                      const BoustrophedonOptions& options = {});

// The lanes of a cell in the order and direction they are driven when it is entered at corner
// `corner` (0-3; bit 0: from its last lane, bit 1: against the sweep direction): across the cell,
// each lane from its end nearer to where the last one ended.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> DrivenLanes(const BoustrophedonCell& cell, int corner);

}  // namespace meander::planner
