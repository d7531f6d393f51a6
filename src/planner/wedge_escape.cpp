#include "meander/planner/wedge_escape.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "meander/control/lane_controller.hpp"
#include "meander/core/angles.hpp"

namespace meander::planner {

bool EscapeWedge(const WedgeEscapeOptions& options, control::RobotInterface& robot,
                 localization::ParticleFilter& filter, double half_axle, const EscapeCycle& on_cycle,
                 const std::function<bool()>& stop) {
  constexpr double kGoldenAngle = 2.399963229728653;  // pi (3 - sqrt 5)
  const double k_odo = filter.options().k_odo;
  const double start_heading = filter.Estimate().theta;
  const int drive_cycles = int(std::ceil(options.run / (options.speed * robot.CycleTime())));
  auto turn_to = [&](double heading) {
    for (int i = 0; i < options.max_turn_cycles && std::abs(AngleDiff(heading, filter.Estimate().theta)) > options.turn_tolerance;
         ++i) {
      const WheelOdometry odo = robot.Step(
          control::TurnOnSpot(heading, filter.Estimate(), options.turn_speed, half_axle, robot.CycleTime()));
      filter.Predict(odo, k_odo);
      on_cycle(odo, false);
    }
  };
  // Straight ahead (speed > 0) or back by up to `distance` [m], the last cycle slower so that it
  // ends there; stops at a bump. Returns the distance driven before the bump (or all of it) and
  // whether it bumped.
  auto drive = [&](double distance, double speed) {
    const double step = std::abs(speed) * robot.CycleTime();
    double driven = 0.0;
    while (distance - driven > 1e-9) {
      const double d = std::min(distance - driven, step);
      const double v = std::copysign(d / robot.CycleTime(), speed);
      const WheelOdometry odo = robot.Step({v, v});
      filter.Predict(odo, k_odo);
      const bool hit = robot.Bumped();
      on_cycle(odo, true);
      if (hit) return std::pair{driven, true};
      driven += d;
    }
    return std::pair{driven, false};
  };
  // To about the middle of the free space here: four slow probes at right angles, each driven
  // until it bumps and back; the middle of each pair of opposite probes is the middle of the
  // free space along that axis (exactly so for a round one). A probe that does not bump within
  // options.run is out.
  auto recentre = [&](double heading) {
    const double probe_speed = 0.25 * options.speed;
    double reach[4];
    for (int i = 0; i < 4; ++i) {
      turn_to(WrapAngle(heading + i * 0.5 * kPi));
      const auto [d, hit] = drive(options.run, probe_speed);
      if (!hit) return true;
      reach[i] = d;
      drive(d, -probe_speed);
    }
    const Eigen::Vector2d u(std::cos(heading), std::sin(heading)), v(-u.y(), u.x());
    const Eigen::Vector2d to = 0.5 * (reach[0] - reach[2]) * u + 0.5 * (reach[1] - reach[3]) * v;
    if (to.norm() > 0.002) {
      turn_to(std::atan2(to.y(), to.x()));
      drive(to.norm(), probe_speed);
    }
    return false;
  };
  for (int k = 1; k <= options.tries && !stop(); ++k) {
    if (options.recentre_every > 0 && (k - 1) % options.recentre_every == 0 &&
        recentre(WrapAngle(start_heading + k * kGoldenAngle)))
      return true;
    turn_to(WrapAngle(start_heading + k * kGoldenAngle));
    bool bumped = false;
    int driven = 0;
    for (int i = 0; i < drive_cycles && !bumped; ++i) {
      const WheelOdometry odo = robot.Step({options.speed, options.speed});
      filter.Predict(odo, k_odo);
      bumped = robot.Bumped();
      driven += !bumped;
      on_cycle(odo, true);
    }
    if (!bumped) return true;
    // Back to where the try began, so that every try starts from the same place: the gaps are
    // then a fixed set of headings, and the tries do not wander into a corner of the cage.
    for (int i = 0; i < driven; ++i) {
      const WheelOdometry odo = robot.Step({-options.speed, -options.speed});
      filter.Predict(odo, k_odo);
      const bool hit = robot.Bumped();
      on_cycle(odo, true);
      if (hit) break;
    }
  }
  return false;
}

}  // namespace meander::planner
