#pragma once
// The way back along the trail the body drove: backing out of where it got stuck (robot side:
// the trail is the estimated path). Pure function.
//
// Why loops are cut, and only between points within a few centimetres: wedged among a chair's
// legs (which the eight beams mostly miss), the body has often circled inside the cage for
// metres; the last 0.4 m of its trail lead back round the circle, not out (family apartment,
// min-warping, session 14: a pass wedged four times in the same cage and ended there). Cutting
// each loop at the oldest point within `shortcut` of where it closes leaves the way in. A cut
// between two points the body's centre stood on, 5 cm apart, cannot cross a leg the body
// cleared at both; a longer cut could.

#include <limits>
#include <vector>

#include <Eigen/Core>

namespace meander::planner {

struct RetraceOptions {
  double length = 0.4;        // [m] way back at least
  double reach = 0.0;         // [m] ... and on until this far (straight) from the trail's end
  double max_length = std::numeric_limits<double>::infinity();  // [m] but never more way than this
  double shortcut = 0.0;      // [m] loops closing within this are cut; 0: none
  double start_clear = 0.1;   // [m] the trail's last stretch within this of its end is skipped (a
                              // back-off from a bump: retracing it drives into the contact again)
  double spacing = 0.05;      // [m] a point of the way back every this far at least
};

// `trail` oldest point first; the way back starts at its last point and follows it backwards.
// Fewer than two points when the trail never leaves start_clear.
std::vector<Eigen::Vector2d> RetraceTrail(const std::vector<Eigen::Vector2d>& trail, const RetraceOptions& options);

}  // namespace meander::planner
