#include "meander/localization/wheel_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace meander::localization {

WheelCalibration::WheelCalibration(const WheelCalibrationOptions& options, double axle)
    : options_(options), axle_(axle) {}

void WheelCalibration::Apply(double& ds_left, double& ds_right) const {
  ds_left *= 1.0 - scale_;
  ds_right *= 1.0 + scale_;
}

void WheelCalibration::AddTravel(double ds_left, double ds_right) { since_ += 0.5 * (ds_left + ds_right); }

void WheelCalibration::ObserveCorrection(double dtheta) {
  const double s = since_;
  since_ = 0.0;
  if (!std::isfinite(dtheta) || std::abs(dtheta) > options_.max_turn) return;
  // Heading turned per unit of scale error over this travel; z = the scale that would have
  // predicted the corrected heading.
  const double x = 2.0 * s / axle_;
  if (std::abs(x) < 1e-9) return;
  const double fade = std::exp(-std::abs(s) / options_.forget_distance);
  sxx_ = fade * sxx_ + x * x;
  sxz_ = fade * sxz_ + x * (x * scale_ + dtheta);
  evidence_ += std::abs(s);
  if (evidence_ >= options_.min_distance && sxx_ > 0.0)
    scale_ = std::clamp(sxz_ / sxx_, -options_.max_scale, options_.max_scale);
}

}  // namespace meander::localization
