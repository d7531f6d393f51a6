#include "meander/sim/wheel_noise.hpp"

#include <cmath>

namespace meander::sim {

control::WheelCommand RealWheelSpeeds(const control::WheelCommand& commanded,
                                      const WheelNoiseOptions& options, Rng& rng) {
  // Both normals are drawn every cycle, even for a zero speed, so that the stream stays aligned
  // whatever the commands (same seed, same noise sequence).
  const double nl = rng.Normal(), nr = rng.Normal();
  control::WheelCommand real;
  real.v_left = (1.0 + options.eta_left) * commanded.v_left + nl * std::abs(options.epsilon * commanded.v_left);
  real.v_right = (1.0 + options.eta_right) * commanded.v_right + nr * std::abs(options.epsilon * commanded.v_right);
  return real;
}

}  // namespace meander::sim
