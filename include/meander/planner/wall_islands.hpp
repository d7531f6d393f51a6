#pragma once
// Walls and furniture the edge pass never went round (robot side, on the belief map). The pass
// follows one wall from the dock until the loop closes: the outer boundary of the floor. What
// stands free of it is an island the pass never sees up close: the stretch of wall between two
// doors of rooms that also open into each other (three doors make a loop round it), a sofa or a
// bed in the middle of a room, a kitchen island. Pure function.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "meander/core/pose2.hpp"
#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

struct WallIslandOptions {
  // [m] a rim cell is followed when a trail point is this near its centre (the pass's body
  // centre runs about radius + clearance = 0.17 m off the wall; 0.3 allows for the estimate).
  double followed_reach = 0.3;
  // An island whose rim is followed to more than this share is done.
  double max_followed_share = 0.5;
  // [m] rims shorter than this are legs and posts, which a wall follower cannot go round.
  double min_rim = 1.5;
  // [m] the approach poses stand this far from the rim cell's centre (robot radius + a few cm).
  double approach_distance = 0.21;
  // [m] one approach pose per this much rim.
  double approach_spacing = 0.3;
};

// A free-standing obstacle component of the belief and the poses from which to follow it, the
// island on the body's left (heading along the rim, counterclockwise round the island).
struct WallIsland {
  double rim_m = 0.0;          // [m] rim cells (occupied, beside a free cell) times the cell size
  double followed_share = 0.0;  // share of the rim within followed_reach of a trail
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  std::vector<Pose2> approaches;  // on free cells beside rim cells no trail came near
};

// The 8-connected components of occupied cells with a rim of at least min_rim whose rim the
// trails (estimated positions of earlier passes) followed to at most max_followed_share, largest
// rim first. Approach poses are on free cells only; whether the body fits there is the caller's.
std::vector<WallIsland> UnfollowedWallIslands(const occupancy::OccupancyGrid2D& grid,
                                              const std::vector<Eigen::Vector2d>& trail,
                                              const WallIslandOptions& options = {});

}  // namespace meander::planner
