#pragma once
// The dominant wall direction of a grid, modulo 90 degrees (rooms are mostly rectangles whatever
// the map's rotation). A pure function both sides use: the world side for a chosen dock (it faces
// along its wall, and the first lane, along the dock's heading, must not run into that wall or
// away from it), the robot side for each room's lane direction on its own belief.

#include <cstdint>
#include <optional>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

struct WallAxisOptions {
  double coarse_step = 0.004363;  // [rad] steps over the quarter turn (0.25 degrees)
  double coarse_width = 0.05;     // [m] kernel of the coarse steps (a wall 5 m long a step off spreads 2 cm)
  int coarse_faces = 20000;       // faces the coarse steps use at most (every k-th of a large plan)
  // The best coarse score must be this many times the mean over the quarter turn (1.5): round
  // rooms, or walls in every direction, have no dominant one.
  double min_prominence = 1.5;
};

// By projection profiles, as document deskewing finds a page's skew: the centres of the free
// cells beside blocked ones (the walls' faces), projected onto the normals of a and a + 90°,
// pile up most closely when a runs along the walls. Closeness is the sum over pairs of faces of
// a triangular kernel of their distance along the normal; it is searched over the quarter turn,
// then in steps of a tenth and a hundredth round the best with kernels 4 and 2 cells wide, and
// the grid's axes win ties (maps are mostly drawn in them). [rad, in [0, pi/2)], within a few
// thousandths of a degree of straight walls drawn at any angle. The clearance gradient's vote
// used before was degrees off stair-stepped walls (HouseExpo 75555... turned by 17 degrees:
// 18.35; two rooms at 81 degrees: no clear peak at all), and a first lane along a 5 m wall
// 1.35 degrees off ran into it after a metre. nullopt: fewer than two faces, or no direction
// prominent enough.
std::optional<double> DominantWallDirection(const occupancy::GridGeometry& g, const std::vector<uint8_t>& blocked,
                                            const WallAxisOptions& options = {});

}  // namespace meander::eval
