#pragma once
// Follows a transit path (a polyline from the TransitPlanner) with the robot's ESTIMATED pose
// (robot side): pure pursuit toward a point a look-ahead distance further along the path, a turn
// on the spot first when the path lies far off the heading, and a final turn to the requested
// heading (the next part's first-lane direction). Paper §10.1: "the path is followed while
// continuously updating the position estimate by referring to nearby landmark views" — the
// estimate comes from the particle filter, which the caller keeps correcting.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "meander/control/robot_interface.hpp"
#include "meander/core/pose2.hpp"

namespace meander::planner {

struct PathFollowerOptions {
  double speed = 0.1;             // [m/s] forward speed (§5.2: v0 = 0.1 m/s in simulation)
  double turn_speed = 0.1;        // [m/s] wheel speed of a turn on the spot (§5.2: ±0.1 m/s)
  double lookahead = 0.25;        // [m] pure-pursuit look-ahead distance
  double turn_in_place_angle = 0.6;  // [rad] larger heading errors are turned on the spot first
  double goal_tolerance = 0.03;   // [m] the end of the path is reached within this distance
  double heading_tolerance = 0.03;  // [rad] final heading accuracy
  double turn_gain = 1.0;         // [(m/s)/rad] wheel speed per rad of error near the target heading

  template <class V>
  void Visit(V& v) {
    v("speed", speed, 0.01, 1.0, "forward speed on transit paths [m/s] (§5.2: 0.1)");
    v("turn_speed", turn_speed, 0.01, 1.0, "wheel speed of turns on the spot [m/s] (§5.2: 0.1)");
    v("lookahead", lookahead, 0.02, 2.0, "pure-pursuit look-ahead distance [m] (0.25)");
    v("turn_in_place_angle", turn_in_place_angle, 0.05, 3.14, "heading error turned on the spot first [rad] (0.6)");
    v("goal_tolerance", goal_tolerance, 0.005, 0.5, "distance at which the path end is reached [m] (0.03)");
    v("heading_tolerance", heading_tolerance, 0.001, 0.5, "final heading accuracy [rad] (0.03)");
    v("turn_gain", turn_gain, 0.01, 100.0, "turn wheel speed per rad of error near the target [(m/s)/rad] (1)");
  }
};

enum class FollowPhase { kTurnToPath, kTrack, kFinalTurn, kDone };

class PathFollower {
 public:
  // path: at least one point; final_heading: turn to it at the end (none: stop where reached).
  // half_axle [m]: wheel distance from the centre (§5.1: 0.1545).
  PathFollower(const PathFollowerOptions& options, std::vector<Eigen::Vector2d> path,
               std::optional<double> final_heading, double half_axle);

  // The wheel command for the next control cycle given the current estimate.
  control::WheelCommand Step(const Pose2& estimate);
  FollowPhase phase() const { return phase_; }
  bool done() const { return phase_ == FollowPhase::kDone; }
  // Distance along the path still to go [m], from the last projection.
  double remaining() const;
  // Follow the path shifted sideways by `shift` [m] (positive: to the left of its direction):
  // a caller holding the body at a measured distance from a wall (sweeps along edges).
  void SetLateralShift(double shift) { shift_ = shift; }
  double lateral_shift() const { return shift_; }
  // Signed distance [m] of the last position from the unshifted path (left positive), at the
  // last projection.
  double lateral_offset() const { return offset_; }
  // Tracking the path (not turning on the spot toward it or to the final heading).
  bool tracking() const { return phase_ == FollowPhase::kTrack; }

 private:
  control::WheelCommand TurnToward(double heading_error) const;
  Eigen::Vector2d LookaheadPoint(const Eigen::Vector2d& p);

  PathFollowerOptions options_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;  // arc length at each vertex
  std::optional<double> final_heading_;
  double half_axle_;
  FollowPhase phase_ = FollowPhase::kTurnToPath;
  double progress_ = 0.0;  // arc length of the last projection (never decreases)
  double shift_ = 0.0;     // [m] lateral shift of the followed line
  double offset_ = 0.0;    // [m] last lateral offset from the path
  // Left normal of the path at arc length s.
  Eigen::Vector2d NormalAt(double s) const;
};

}  // namespace meander::planner
