#pragma once
// Options of one meander part (paper §4.1, §8.2, §8.3; DESIGN.md §3). Defaults are the paper's
// simulation values.

namespace meander::meander {

struct MeanderPartOptions {
  double lane_distance = 0.3;      // [m] inter-lane distance (§4.1: 0.3, slightly below the diameter)
  double node_distance = 0.1;      // [m] D: a map node and a homing correction every D on a lane (§3.3, §8.2)
  int max_snapshots = 20;          // snapshots (map nodes) per lane (§8.2: 20)
  int max_lanes = 14;              // lanes per part (§8.2: 14)
  double front_stop = 0.3;         // [m] a lane ends when the obstacle ahead is closer than this to the front (§8.3)
  double side_clearance = 0.05;    // [m] a further lane fits when the body keeps this from the obstacle beside it
  double turn_tolerance = 0.005;   // [rad] a turn on the spot ends within this of its target heading
  // Compass-only corrections in turns and lane switches, after every this many metres of wheel
  // travel (each wheel covers 0.1 m/s in a turn: about every 10 cycles, as on lanes, §3.3).
  double turn_correction_distance = 0.1;
  bool corrections = true;         // false: odometry only, no range or homing corrections (§8.1, Fig. 10)
  int max_cycles = 100000;         // safety limit on control cycles per part
  // With PartSpec::cleaned_share: a lane ends when at least cleaned_stop_share of the strip
  // cleaned_lookahead ahead of the body's centre, cleaned_strip wide, is already cleaned. The strip
  // is half the port: the neighbouring lanes' strips start a port half-width to either side.
  double cleaned_lookahead = 0.3;  // [m]
  double cleaned_strip = 0.15;     // [m]
  double cleaned_stop_share = 0.8;
  // With PartSpec::partial_last_lane: the shortest step to a closer last lane [m].
  double min_partial_shift = 0.08;
  // Planned parts (PartSpec::planned_lanes): a lane that an obstacle ends more than this before
  // its planned end counts as short (the executor replans); a lane switch shorter than this is
  // only a turn.
  double planned_short_tolerance = 0.15;  // [m]
  double planned_switch_min = 0.02;       // [m]
  // A first lane along a wall ends where the wall bends (WallBendDetector): when its range
  // corrections turn the estimate by more than wall_bend_limit within wall_bend_window of travel.
  // A straight wall's corrections only undo the odometry's heading drift (η = ∓0.025: about
  // 0.08 rad in 0.5 m before the wheel scale is learned). 0: off, the paper's part (its rooms
  // have straight walls); clean runs set cleaner.wall_bend_limit (0.3).
  double wall_bend_limit = 0.0;   // [rad]
  double wall_bend_window = 0.5;  // [m]
  // PartSpec::wall_lost_distance: a wall-side beam sees the followed wall when its reading is
  // within this of the distance the estimate expects.
  double wall_lost_gate = 0.15;     // [m]

  template <class V>
  void Visit(V& v) {
    v("lane_distance", lane_distance, 0.05, 2.0, "inter-lane distance [m] (paper §4.1: 0.3; clean runs: cleaner.lane_distance)");
    v("node_distance", node_distance, 0.01, 1.0, "map node / homing correction spacing D [m] (§3.3: 0.1)");
    v("max_snapshots", max_snapshots, 2, 10000, "snapshots per lane (§8.2: 20)");
    v("max_lanes", max_lanes, 1, 10000, "lanes per part (§8.2: 14)");
    v("front_stop", front_stop, 0.0, 2.0, "lane ends when the obstacle ahead is closer to the front [m] (§8.3: 0.3)");
    v("side_clearance", side_clearance, 0.0, 1.0, "clearance a further lane needs beside it [m]");
    v("turn_tolerance", turn_tolerance, 1e-6, 0.5, "turn on the spot ends within this of the target [rad]");
    v("turn_correction_distance", turn_correction_distance, 0.01, 10.0,
      "compass correction in turns/switches every this much wheel travel [m] (§4.1)");
    v("corrections", corrections, "apply range and homing corrections (false: pure odometry, §8.1)");
    v("max_cycles", max_cycles, 1, 100000000, "safety limit of control cycles per part");
    v("cleaned_lookahead", cleaned_lookahead, 0.05, 5.0, "whole-apartment runs: strip ahead checked for cleaned floor [m] (0.3)");
    v("cleaned_strip", cleaned_strip, 0.01, 2.0, "whole-apartment runs: width of that strip [m] (0.15, half the port)");
    v("min_partial_shift", min_partial_shift, 0.0, 2.0, "whole-apartment runs: shortest step to a closer last lane beside an obstacle [m] (0.08)");
    v("planned_short_tolerance", planned_short_tolerance, 0.0, 10.0, "planned parts: a lane ended this much before its planned end is short [m] (0.15)");
    v("planned_switch_min", planned_switch_min, 0.0, 1.0, "planned parts: a lane switch shorter than this is only a turn [m] (0.02)");
    v("wall_bend_limit", wall_bend_limit, 0.0, 3.2, "a first lane along a wall ends where its range corrections turn the estimate by more than this within wall_bend_window [rad] (0: off, the paper's part; clean runs: cleaner.wall_bend_limit)");
    v("wall_bend_window", wall_bend_window, 0.05, 10.0, "... of lane travel [m] (0.5)");
    v("wall_lost_gate", wall_lost_gate, 0.01, 1.0, "whole-apartment runs: a side beam sees the wall the first lane follows when its reading is this near the distance expected [m] (0.15)");
    v("cleaned_stop_share", cleaned_stop_share, 0.0, 1.0, "whole-apartment runs: a lane ends when this share of the strip ahead is cleaned (0.8)");
  }
};

}  // namespace meander::meander
