#pragma once
// The paper's homing noise model (§5.4) behind the robot-side homing interface: the true home
// vector angle and compass from the true capture poses, each drawn from a von Mises distribution
// with kappa = 1/sigma^2. World side — it reads the truth through the CaptureLog; the robot sees
// only the HomingMeasurement, exactly as it would from min-warping.

#include "meander/core/random.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/sim/capture_log.hpp"

namespace meander::sim {

struct NoiseModelHomingOptions {
  double sigma_home = 0.1;     // [rad] home vector angle noise (§5.4: sigma_H = 0.1)
  double sigma_compass = 0.1;  // [rad] visual compass noise (§5.4: sigma_C = 0.1)

  template <class V>
  void Visit(V& v) {
    v("sigma_home", sigma_home, 0.0, 3.0, "home vector noise of the homing noise model [rad] (paper §5.4: 0.1)");
    v("sigma_compass", sigma_compass, 0.0, 3.0, "visual compass noise of the homing noise model [rad] (§5.4: 0.1)");
  }
};

class NoiseModelHoming : public homing::HomingMethod {
 public:
  // log must outlive this object; rng is this method's own stream ("homing_noise").
  NoiseModelHoming(const CaptureLog& log, const NoiseModelHomingOptions& options, Rng rng);

  homing::HomingMeasurement Home(const homing::View& snapshot, const homing::View& current,
                                 const std::optional<homing::HomingPrediction>& prediction) override;
  bool NeedsImages() const override { return false; }

 private:
  const CaptureLog& log_;
  NoiseModelHomingOptions options_;
  Rng rng_;
};

// The noise-free home angle and compass between two true poses (DESIGN.md §3 conventions):
// home = direction current -> snapshot in the current frame, compass = theta_snap - theta_cur.
homing::HomingMeasurement TrueHoming(const Pose2& snapshot, const Pose2& current);

}  // namespace meander::sim
