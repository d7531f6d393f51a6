#pragma once
// Whether the robot's own occupancy map lets one place see another: no cell it believes occupied
// lies on the straight segment between them. Landmark choice by distance alone takes map nodes
// on the far side of a wall (the living room's nodes 0.5 m from a robot in the hall); their views
// show a different room, so min-warping either finds no match, which costs the homing call and
// leaves the robot on odometry, or a wrong one.

#include <Eigen/Core>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

// True when no occupied cell of the grid is crossed by the segment from a to b, leaving out the
// cells whose centres lie within end_margin [m] of either end (the ends are estimated robot
// positions, and a body beside a wall has wall cells within a cell or two of its estimate).
// Unknown cells do not block: what was never seen may be open. Cells are visited exactly
// (Amanatides–Woo traversal), so a thin wall of one cell is never stepped over.
bool SightLineClear(const OccupancyGrid2D& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    double end_margin = 0.1);

}  // namespace meander::occupancy
