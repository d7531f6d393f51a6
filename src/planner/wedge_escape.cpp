#include "meander/planner/wedge_escape.hpp"

#include <cmath>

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
  for (int k = 1; k <= options.tries && !stop(); ++k) {
    const double heading = WrapAngle(start_heading + k * kGoldenAngle);
    for (int i = 0; i < options.max_turn_cycles && std::abs(AngleDiff(heading, filter.Estimate().theta)) > options.turn_tolerance;
         ++i) {
      const WheelOdometry odo = robot.Step(
          control::TurnOnSpot(heading, filter.Estimate(), options.turn_speed, half_axle, robot.CycleTime()));
      filter.Predict(odo, k_odo);
      on_cycle(odo, false);
    }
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
