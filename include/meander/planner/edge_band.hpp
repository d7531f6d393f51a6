#pragma once
// The floor the edge pass will clean (robot side, on the belief map): the band along what the
// robot has seen occupied. The pass's port reaches 0.02-0.32 m from the wall it follows; a part
// that counted this band as its gain would chase it with two-lane parts along every wall, each
// reached by a transit, and the pass would clean it again. Pure function.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

// Non-zero for every cell whose centre is within `band` [m] of an occupied cell's centre.
std::vector<uint8_t> EdgePassBand(const occupancy::OccupancyGrid2D& grid, double band);

// The free cells of that band within `reach` [m] of the edge pass's trail (estimated positions,
// in order): the floor the pass's port swept beside the walls it followed. The robot's cleaned
// map, drawn at estimates a few centimetres off, may show a sliver between trail and wall there
// that the port did sweep; sweeping it again bumps the wall. Cell indices, each once, in trail order.
std::vector<size_t> EdgeBandAlongTrail(const occupancy::OccupancyGrid2D& grid, const std::vector<Eigen::Vector2d>& trail,
                                       double band, double reach);

}  // namespace meander::planner
