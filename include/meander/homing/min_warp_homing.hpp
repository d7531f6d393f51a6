#pragma once
// Min-warping (paper §2) behind the particle filter's homing interface. Keeps the search
// geometry of the last image width and the table memory between calls, so one call costs only
// the table building and the search. Not thread-safe (one instance per thread).
//
// Result (see min_warp.hpp): home_angle = α − ψ + π (the paper's θ_H), compass = −ψ (the paper's
// θ_C = θ_snapshot − θ_current), match_value = best sum of column distances [J² units].

#include <memory>

#include "meander/homing/homing_method.hpp"
#include "meander/homing/min_warp.hpp"

namespace meander::homing {

class MinWarpHoming : public HomingMethod {
 public:
  // Throws InputError when the options are invalid (scale set).
  explicit MinWarpHoming(MinWarpOptions options);

  // Invalid measurement when a View has no image. Throws InputError when the images do not fit
  // (sizes differ, a step count does not divide the width).
  HomingMeasurement Home(const View& snapshot, const View& current,
                         const std::optional<HomingPrediction>& prediction) override;
  bool NeedsImages() const override { return true; }
  bool HasMatchRatio() const override { return true; }
  double OutlierRate() const override { return options_.outlier_rate; }

  const MinWarpOptions& options() const { return options_; }

 private:
  MinWarpOptions options_;
  std::shared_ptr<const MinWarpGeometry> geometry_;
  ScalePlaneStack forward_, backward_;
};

}  // namespace meander::homing
