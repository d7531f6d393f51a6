#pragma once
// Reactive wall following on the side range beams: the edge pass of a whole-apartment run.
//
// Why a reactive controller and not a planned path: the floor a meander part leaves is a band
// along every wall its lanes run toward (the suction port is a segment through the body's
// centre, so a lane ending 5 cm before a wall leaves 0.2 m uncleaned in front of it). Only a body
// driving along the wall, a centimetre or two from it, cleans that band; the belief map (5 cm
// cells, at estimated poses) cannot place a path that close, the side beams can. Robot side: the
// controller sees nothing but range scans, its own commands and the bumper; it knows no pose.
//
//   follow     the wall beside the body is a line through the hits of the ±90° and ±60° beams;
//              its distance d and angle α to the heading are tracked by a small predict/correct
//              filter (the two beams are only 10 cm apart on the wall, so a single scan's angle
//              has 0.14 rad of noise at σ_R = 1 cm) and steered to d* = radius + clearance;
//   inner      the obstacle ahead is within front_stop: turn on the spot away from the wall
//              until the side beams see a wall parallel again (the corner's other wall);
//   outer      the side beam loses the wall (it ended: a door frame, the end of a cupboard):
//              arc toward the wall side around the corner at radius d*, until the beams find
//              the wall's next face. What is ahead is judged along that arc, not straight on:
//              rounding a cupboard's end with a bed's corner 0.36 m beyond it (a diagonal gap the
//              body passes with 2.5 cm to spare), the straight look saw the bed and turned away;
//              the strip behind the gap was never cleaned (family apartment, 1.4 m^2). So that
//              the arc's centre is the corner, the body first turns on the spot by the angle the
//              detection's delay carried it past the corner; an arc blocked with the way
//              straight on free is the far corner of a thin wall (a door frame): straight on;
//   bumped     reverse a little, turn away from the wall by bump_turn, go on. A bump while
//              reversing turns away at once; a bump while turning (the wheels' noise moved the
//              body a hair into what it grazes: a pure turn cannot collide) drives ahead a little
//              on the turned-away heading, which leads away from the wall (reversing there would
//              lead into it: measured, the body touching a sideboard's front alternated between
//              reversing and turning, bumping at every cycle, until the pass gave up as wedged).
//
// The wall is on one fixed side (left: counter-clockwise around a room, right: clockwise).
// Deterministic: the command is a function of the scans and the bumper flags so far.

#include "meander/control/robot_interface.hpp"
#include "meander/core/sensor_data.hpp"

namespace meander::planner {

struct WallFollowerOptions {
  // [m] body rim to the followed wall: the cleanable band starts 1.5 cm out and the port reaches
  // 1.5 cm beyond the rim (studio, perfect localisation: 0.015 -> 92.6 %, 0.005 -> 94.7 %)
  double clearance = 0.005;
  double speed = 0.1;            // [m/s] along the wall (§5.2: v0 = 0.1 m/s)
  double turn_speed = 0.1;       // [m/s] wheel speed of turns on the spot (§5.2)
  double front_stop = 0.04;      // [m] an obstacle ahead this close to the front starts an inner-corner turn
  double lost_margin = 0.1;      // [m] the side beam reads this much beyond the tracked wall: it ended
  double distance_gain = 10.0;   // [rad/s per m] of distance error (with angle_gain: critically damped at 0.1 m/s)
  double angle_gain = 2.0;       // [1/s] per rad of angle to the wall
  double max_turn_rate = 1.0;    // [rad/s] while following
  double filter_gain = 0.25;     // weight of a new scan in the tracked distance and angle
  double outlier = 0.06;         // [m] a reading this far off the tracked wall is ignored (a chair leg)
  double backoff = 0.03;         // [m] reversed after a bump
  double bump_turn = 0.4;        // [rad] turned away from the wall after a bump
  // After a bump (a leg or a skirting the beams miss) the wall is followed bump_offset further
  // off for the next bump_detour metres, another bump_offset for each further bump there (at
  // most max_offset): the body goes round what it hit instead of into it again.
  double bump_offset = 0.05;     // [m] (0.1 went round more than it had to: studio 94.5 -> 91.7 %)
  double bump_detour = 0.5;      // [m]
  double max_offset = 0.2;       // [m]
  // Within corner_zone of an obstacle ahead the wall is followed corner_margin further off: the
  // turn on the spot in the corner drifts by the wheel noise (ε = 0.2: about 7 mm over a quarter
  // turn), more than `clearance` (measured: wedged in corners on most noisy runs without it).
  double corner_zone = 0.3;      // [m]
  double corner_margin = 0.02;   // [m]

  template <class V>
  void Visit(V& v) {
    v("clearance", clearance, 0.0, 0.3, "body clearance to the followed wall [m] (0.005)");
    v("speed", speed, 0.01, 1.0, "forward speed along the wall [m/s] (0.1)");
    v("turn_speed", turn_speed, 0.01, 1.0, "wheel speed of turns on the spot [m/s] (0.1)");
    v("front_stop", front_stop, 0.0, 0.5, "obstacle ahead this close to the front: inner-corner turn [m] (0.04)");
    v("lost_margin", lost_margin, 0.01, 1.0, "side reading this far beyond the wall: the wall ended [m] (0.1)");
    v("distance_gain", distance_gain, 0.0, 1000.0, "turn rate per metre of distance error [rad/s/m] (10)");
    v("angle_gain", angle_gain, 0.0, 100.0, "turn rate per rad of angle to the wall [1/s] (2)");
    v("max_turn_rate", max_turn_rate, 0.01, 10.0, "largest turn rate while following [rad/s] (1)");
    v("filter_gain", filter_gain, 0.01, 1.0, "weight of a new scan in the tracked wall (0.25)");
    v("outlier", outlier, 0.005, 1.0, "readings this far off the tracked wall are ignored [m] (0.06)");
    v("backoff", backoff, 0.0, 0.5, "reversed after a bump [m] (0.03)");
    v("bump_turn", bump_turn, 0.0, 3.14, "turned away from the wall after a bump [rad] (0.4)");
    v("bump_offset", bump_offset, 0.0, 1.0, "after a bump the wall is followed this much further off [m] (0.05)");
    v("bump_detour", bump_detour, 0.0, 10.0, "... for this far [m] (0.5)");
    v("max_offset", max_offset, 0.0, 2.0, "largest offset after bumps in a row [m] (0.2)");
    v("corner_zone", corner_zone, 0.0, 2.0, "an obstacle this near ahead: the wall is followed corner_margin further off [m] (0.3)");
    v("corner_margin", corner_margin, 0.0, 0.5, "extra clearance approaching a corner [m] (0.02)");
  }
};

enum class WallSide { kLeft, kRight };
enum class WallFollowMode { kFollow, kInnerCorner, kOuterCorner, kBackOff, kBumpTurn, kBumpAhead };

class WallFollower {
 public:
  // radius: body radius [m]; half_axle: wheel distance from the centre [m]; dt: control cycle [s].
  WallFollower(const WallFollowerOptions& options, double radius, double half_axle, double dt, WallSide side);

  // The command for the next cycle, given the scan now and whether the last cycle bumped.
  control::WheelCommand Step(const RangeScan& scan, bool bumped);

  WallFollowMode mode() const { return mode_; }

  // Starts afresh (the body was moved by something else: backed out of a wedge), the wall
  // followed `offset` further off for the next `distance` of travel: round what wedged it.
  void Bypass(double offset, double distance);

 private:
  struct Line {
    bool valid = false;
    double d = 0.0, alpha = 0.0;
  };
  // Readings in the canonical frame (wall on the left).
  Line SideLine(const RangeScan& scan) const;
  double Beam(const RangeScan& scan, double bearing_deg, bool* hit) const;
  double FrontClearance(const RangeScan& scan) const;
  // [m] arc length the body can drive on the outer-corner arc (radius turn_radius toward the
  // wall) before a hit comes within its rim; infinity when none does within look_ahead [m].
  double ArcClearance(const RangeScan& scan, double turn_radius, double look_ahead) const;
  control::WheelCommand Command(double v, double omega);  // canonical ω, mirrored here; remembered for the prediction
  // One cycle of rounding an outer corner: the pivot onto the tangent, then the arc of radius `arc`.
  control::WheelCommand OuterCornerStep(double arc);

  WallFollowerOptions o_;
  double radius_, half_axle_, dt_;
  double sign_;  // +1 wall on the left, -1 on the right
  WallFollowMode mode_ = WallFollowMode::kFollow;
  bool tracking_ = false;
  // The tracked wall: distance of the centre [m], angle to the heading [rad] (toward the wall negative).
  double d_ = 0.0, alpha_ = 0.0;
  double last_omega_ = 0.0, last_v_ = 0.0;  // canonical, for the filter's prediction
  double left_ = 0.0;    // backoff distance or bump turn still to go
  int lost_ = 0;         // consecutive scans without the wall beside
  double since_lost_ = 0.0;  // [m] driven since the first of them
  double pivot_ = 0.0;   // [rad] still to turn toward the wall before the outer-corner arc
  int rejected_ = 0;     // consecutive outliers
  double turned_ = 0.0;  // [rad] in the current corner
  double offset_ = 0.0;  // [m] added to the wall distance after bumps
  double detour_ = 0.0;  // [m] still to go with that offset
};

}  // namespace meander::planner
