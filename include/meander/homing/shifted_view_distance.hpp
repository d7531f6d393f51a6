#pragma once
// How alike two panoramic views taken at nearly the same heading are: the mean absolute
// difference of their pixels, minimised over small cyclic shifts along the azimuth (a turn of
// the robot shifts the image by columns). Not in the paper. Used to recognise a stretch of wall
// the robot drove along before, with the wall on the same side at the same distance
// (planner/start_stretch_matcher.hpp): there the views differ by a centimetre of position and a
// few degrees of heading, and a full min-warping search (16 ms, a whole-circle compass) would
// answer a question that is not asked. This costs about 2 x max_shift + 1 passes over the image.
//
// Robot side: it sees two images, no poses.

#include "meander/core/panorama.hpp"

namespace meander::homing {

struct ShiftedDistance {
  double distance = 0.0;  // [grey levels] mean |a - b| at the best shift (infinite: shapes differ)
  // [rad] the compass at the best shift, θ_a − θ_b (the paper's θ_C with a the snapshot), refined
  // to a fraction of a column by a parabola through the best shift and its two neighbours.
  double compass = 0.0;
};

// Views of different shapes (or empty ones) give an infinite distance.
ShiftedDistance ShiftedViewDistance(const Panorama& a, const Panorama& b, int max_shift);

}  // namespace meander::homing
