#include "meander/sim/noise_model_homing.hpp"

#include <cmath>

namespace meander::sim {

homing::HomingMeasurement TrueHoming(const Pose2& snapshot, const Pose2& current) {
  homing::HomingMeasurement m;
  m.valid = true;
  m.home_angle = WrapAngle(std::atan2(snapshot.y - current.y, snapshot.x - current.x) - current.theta);
  m.compass = WrapAngle(snapshot.theta - current.theta);
  return m;
}

NoiseModelHoming::NoiseModelHoming(const CaptureLog& log, const NoiseModelHomingOptions& options, Rng rng)
    : log_(log), options_(options), rng_(rng) {}

homing::HomingMeasurement NoiseModelHoming::Home(const homing::View& snapshot, const homing::View& current,
                                                 const std::optional<homing::HomingPrediction>&) {
  const homing::HomingMeasurement truth =
      TrueHoming(log_.Get(snapshot.capture_id).true_pose, log_.Get(current.capture_id).true_pose);
  // kappa = 1/sigma^2 (§5.4); sigma = 0 means a perfect measurement.
  auto draw = [this](double mean, double sigma) {
    return sigma <= 0.0 ? mean : rng_.VonMises(mean, 1.0 / (sigma * sigma));
  };
  homing::HomingMeasurement m = truth;
  m.home_angle = draw(truth.home_angle, options_.sigma_home);
  m.compass = draw(truth.compass, options_.sigma_compass);
  return m;
}

}  // namespace meander::sim
