#pragma once
// Getting a wedged body out: every way out so far bumped at once, as among chair legs the range
// beams miss. Under a chair whose legs stand 0.34 m apart, the 0.33 m body moves a few cm in any
// direction without a bump, and is out only through one of four gaps with 5 mm to spare each
// side, 0.39 m from the chair's centre. So the robot tries headings in turn and drives each
// until it bumps or has run far enough to be clear; the next try starts wherever the last one
// bumped and drove back, which the wheel noise shifts by the few mm a gap needs.
//
// Robot side: it knows its wheels, its bumper and its estimate only.

#include <functional>

#include "meander/control/robot_interface.hpp"
#include "meander/localization/particle_filter.hpp"

namespace meander::planner {

// Measured under a chair (tests/planner/wedge_escape_test.cpp, 20 seeds, the paper's wheel
// noise): out in 17 of 20 with these defaults; 7 with turn_tolerance 0.01 (the turns dither), 12
// with 0.05; 6-9 at a third or half the speed (the wheel noise, proportional to the speed, is
// what shifts the body between tries); 2 with 48 tries that did not drive back to their start.
struct WedgeEscapeOptions {
  int tries = 150;             // headings tried, golden-angle steps from the start heading
  double run = 0.6;            // [m] a drive this long without a bump says the body is out
  double speed = 0.1;          // [m/s] forward speed of the drives (and back)
  double turn_speed = 0.1;     // [m/s] wheel speed of the turns on the spot
  double turn_tolerance = 0.02;  // [rad] a turn ends this near its heading (estimate)
  int max_turn_cycles = 200;   // and after this many cycles at the latest
  // Before the first try and then after every this many, the body probes the free space around
  // it and moves to its middle, from which the cage's gaps lie straight ahead at some heading.
  // Without it every try drives back to the first one's start, and from a start off the middle
  // no straight drive passes a gap; only wheel noise moved the start (measured,
  // tests/planner/wedge_escape_test.cpp, 0.07 m off the middle, wheels without noise: out in 2
  // of 20 without it). 0: never.
  int recentre_every = 6;
};

// One cycle of motion happened: its odometry, and whether it was a drive (not a turn).
using EscapeCycle = std::function<void(const WheelOdometry& odometry, bool driving)>;

// Tries options.tries headings, the k-th at start + k x the golden angle (no two alike, spread
// evenly however many are tried), turning on the spot to each (the disk touches nothing while it
// turns) and driving until the bumper fires or options.run is driven; after a bump it drives
// back as far as it came, so that every try starts from about the same place. Every cycle goes
// through the filter's prediction (k_odo of the filter's options) and then on_cycle. Every
// options.recentre_every tries, from the first on, it probes and moves to the middle of the free
// space around it. Returns true
// at the first drive that ran its whole length; false when every try bumped or `stop` said so.
bool EscapeWedge(const WedgeEscapeOptions& options, control::RobotInterface& robot,
                 localization::ParticleFilter& filter, double half_axle, const EscapeCycle& on_cycle,
                 const std::function<bool()>& stop);

}  // namespace meander::planner
