#pragma once
// Exact Euclidean distance transform on a grid (Felzenszwalb & Huttenlocher 2012, two passes of
// the 1-D lower-envelope algorithm). Used on both sides: the robot's planner inflates its belief
// map with it, the evaluation finds the cleanable floor of the true plan with it. Pure function.

#include <cstdint>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

// For every cell, the distance [m] from its centre to the centre of the nearest cell whose mask
// entry is non-zero; +infinity when the mask is all zero. mask.size() must equal geometry.size().
std::vector<float> DistanceToMask(const GridGeometry& geometry, const std::vector<uint8_t>& mask);

}  // namespace meander::occupancy
