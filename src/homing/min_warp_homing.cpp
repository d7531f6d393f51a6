#include "meander/homing/min_warp_homing.hpp"

namespace meander::homing {

MinWarpHoming::MinWarpHoming(MinWarpOptions options) : options_(std::move(options)) {
  (void)ParseScaleSet(options_);  // fail at construction, not at the first view
}

std::shared_ptr<const PreparedView> MinWarpHoming::Prepared(const std::shared_ptr<const Panorama>& image, ViewRole role) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it) {
    if (it->image == image && it->role == role) {
      if (it != cache_.begin()) {
        CachedView hit = std::move(*it);
        cache_.erase(it);
        cache_.push_front(std::move(hit));
      }
      return cache_.front().prepared;
    }
  }
  cache_.push_front({image, role, PrepareView(*image, role, options_, geometry_)});
  if (cache_.size() > kCachedViews) cache_.pop_back();
  return cache_.front().prepared;
}

HomingMeasurement MinWarpHoming::Home(const View& snapshot, const View& current,
                                      const std::optional<HomingPrediction>& prediction) {
  if (!snapshot.image || !current.image) return {};
  const Panorama& s = *snapshot.image;
  const Panorama& c = *current.image;
  CheckMinWarpInput(s, c, options_, "min-warping views");
  if (!geometry_ || geometry_->width != s.width) {
    geometry_ = BuildMinWarpGeometry(s.width, options_);
    cache_.clear();  // prepared with the old geometry
  }
  // The reference build works on the images themselves (it is there to check the fast one).
  const bool prepared = options_.implementation != "reference";
  auto build = [&](const std::shared_ptr<const Panorama>& a, const std::shared_ptr<const Panorama>& b,
                   ScalePlaneStack& out) {
    if (!prepared) return BuildScalePlanesInto(*a, *b, options_, geometry_, out);
    const std::shared_ptr<const PreparedView> pa = Prepared(a, ViewRole::kSnapshot);
    const std::shared_ptr<const PreparedView> pb = Prepared(b, ViewRole::kCurrent);
    BuildScalePlanesInto(*pa, *pb, options_, out);
  };
  build(snapshot.image, current.image, forward_);
  HomingMeasurement m = SearchMeasurement(forward_, options_, MakeSearchWindow(options_, prediction));
  if (options_.exchange == "off") return m;
  std::optional<HomingPrediction> swapped;
  if (prediction) swapped = ExchangeViews(*prediction);
  build(current.image, snapshot.image, backward_);
  const HomingMeasurement b = SearchMeasurement(backward_, options_, MakeSearchWindow(options_, swapped));
  return CombineExchanged(m, ExchangeViews(b), options_.exchange);
}

}  // namespace meander::homing
