#include "meander/homing/min_warp_homing.hpp"


namespace meander::homing {

MinWarpHoming::MinWarpHoming(MinWarpOptions options) : options_(std::move(options)) {
  (void)ParseScaleSet(options_);  // fail at construction, not at the first view
}

HomingMeasurement MinWarpHoming::Home(const View& snapshot, const View& current,
                                      const std::optional<HomingPrediction>& prediction) {
  if (!snapshot.image || !current.image) return {};
  const Panorama& s = *snapshot.image;
  const Panorama& c = *current.image;
  CheckMinWarpInput(s, c, options_, "min-warping views");
  if (!geometry_ || geometry_->width != s.width) geometry_ = BuildMinWarpGeometry(s.width, options_);
  BuildScalePlanesInto(s, c, options_, geometry_, forward_);
  HomingMeasurement m = SearchMeasurement(forward_, options_, MakeSearchWindow(options_, prediction));
  if (options_.exchange == "off") return m;
  std::optional<HomingPrediction> swapped;
  if (prediction) swapped = ExchangeViews(*prediction);
  BuildScalePlanesInto(c, s, options_, geometry_, backward_);
  const HomingMeasurement b = SearchMeasurement(backward_, options_, MakeSearchWindow(options_, swapped));
  return CombineExchanged(m, ExchangeViews(b), options_.exchange);
}

}  // namespace meander::homing
