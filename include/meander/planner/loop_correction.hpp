#pragma once
// Spreading a loop closure's correction back along the path that led to it (not in the paper,
// which corrects only with the previous lane's nodes). Robot side: estimated poses in, estimated
// poses out.
//
// The edge pass run before the parts drives round the apartment with no map to home against, and
// its estimate drifts with the wheels' noise, corner after corner. When it recognises the stretch
// it started on (planner/start_stretch_matcher.hpp), the error at that one moment is known; the
// poses before it erred by less, the more so the nearer the start. The wheel noise of eqs. (8, 9)
// grows with the wheels' travel, so the correction is shared out by it: the heading correction
// in proportion to the wheel travel of each step (a turn on the spot counts with half_axle x its
// angle, the wheels' own travel), the path integrated again with the corrected headings, and what
// is left of the position error shared out the same way. The first pose keeps its place and the
// closing pose lands on the target exactly.

#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::planner {

// path[0 .. closing] corrected so that path[closing] becomes `target`; poses after `closing`
// (recorded while the match was confirmed) move rigidly with it. `half_axle` [m] weighs the turns.
// An empty path gives an empty result; closing is clamped to the path.
std::vector<Pose2> SpreadLoopCorrection(const std::vector<Pose2>& path, size_t closing, const Pose2& target,
                                        double half_axle);

}  // namespace meander::planner
