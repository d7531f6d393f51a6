#pragma once
// Odometry noise model of paper §5.2, eqs. (8, 9): the real wheel speed over ground is
//   v_real = (1 + eta) v + N(0, |eps v|)
// with a systematic error eta per wheel (different wheel diameters) and a random one (slip).

#include "meander/control/robot_interface.hpp"
#include "meander/core/random.hpp"

namespace meander::sim {

struct WheelNoiseOptions {
  double eta_left = -0.025;  // systematic speed error, left wheel (§5.2, all experiments: -0.025)
  double eta_right = 0.025;  // systematic speed error, right wheel (§5.2: +0.025)
  double epsilon = 0.2;      // random speed noise, std as a fraction of |v| (§5.2: 0.2; Fig. 2: 0.05)

  template <class V>
  void Visit(V& v) {
    v("eta_left", eta_left, -0.5, 0.5, "systematic left wheel speed error (paper §5.2 eq. 8: -0.025)");
    v("eta_right", eta_right, -0.5, 0.5, "systematic right wheel speed error (§5.2 eq. 9: +0.025)");
    v("epsilon", epsilon, 0.0, 2.0, "random wheel speed noise, std / |v| (§5.2: 0.2)");
  }
};

// One cycle's real wheel speeds for the commanded ones; draws two normals from rng (left first).
control::WheelCommand RealWheelSpeeds(const control::WheelCommand& commanded,
                                      const WheelNoiseOptions& options, Rng& rng);

}  // namespace meander::sim
