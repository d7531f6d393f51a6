#pragma once
// Min-warping (paper §2) behind the particle filter's homing interface. Keeps the search
// geometry of the last image width and the table memory between calls, and the prepared halves
// (PreparedView) of the images it saw last: the current view is paired with every landmark of a
// step, and a map node's view is a landmark for several places on the next lane. So one call
// costs only the dot products and the search. The results are those without the cache, to the
// bit. Not thread-safe (one instance per thread).
//
// Result (see min_warp.hpp): home_angle = α − ψ + π (the paper's θ_H), compass = −ψ (the paper's
// θ_C = θ_snapshot − θ_current), match_value = best sum of column distances [J² units].

#include <deque>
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
  // The prepared half of `image` in `role`, from the cache or made now (then cached).
  std::shared_ptr<const PreparedView> Prepared(const std::shared_ptr<const Panorama>& image, ViewRole role);

  struct CachedView {
    std::shared_ptr<const Panorama> image;  // held, so that its address names it while cached
    ViewRole role;
    std::shared_ptr<const PreparedView> prepared;
  };
  // Most recently used first. About 0.25 MB a snapshot, 0.55 MB a current view at 360 x 30.
  static constexpr size_t kCachedViews = 48;
  std::deque<CachedView> cache_;

  MinWarpOptions options_;
  std::shared_ptr<const MinWarpGeometry> geometry_;
  ScalePlaneStack forward_, backward_;
};

}  // namespace meander::homing
