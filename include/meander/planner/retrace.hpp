#pragma once
// The way the body just came, backwards: out of a corner, a cage of chair legs or a passage too
// tight for a planned path, the one way known to be free is the trail it drove in on (no loops
// cut, unlike the trail home). A retrace is itself driven and becomes part of the estimated
// path; the next retrace must not drive it backwards, which leads straight back into the corner
// (family apartment, seed 1: six sweeps given up in a row from one spot among the kitchen
// chairs, each time 0.5 m out and back in). So the stretches driven as retraces are noted
// (RetraceSpan), and a walk back that meets one goes on from where that retrace ended.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "meander/core/pose2.hpp"

namespace meander::planner {

// Path indices [first, end) were driven as a retrace back to path index `to` (to < first).
struct RetraceSpan {
  size_t first = 0, end = 0, to = 0;
};

struct RetracePath {
  std::vector<Eigen::Vector2d> points;  // from the path's last pose back
  size_t to = 0;                        // path index of the last point (the retrace's end)
};

// The last `length` metres of `path` backwards, a point every 0.05 m or more, starting beyond
// 0.1 m from the last pose (the last centimetres are usually a back-off from a bump: retracing
// them would drive into the contact again). spans: sorted by first, not overlapping. A pure
// function.
RetracePath RetraceTrail(const std::vector<Pose2>& path, const std::vector<RetraceSpan>& spans, double length);

}  // namespace meander::planner
