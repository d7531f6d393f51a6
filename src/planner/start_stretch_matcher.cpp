#include "meander/planner/start_stretch_matcher.hpp"

#include <algorithm>
#include <cmath>

#include "meander/homing/shifted_view_distance.hpp"

namespace meander::planner {

bool StartStretchMatcher::WantsView(double travelled, const Pose2& estimate) const {
  if (matched_) return false;
  if (!recorded_) return travelled >= options_.begin && (next_reference_ < 0.0 || travelled >= next_reference_);
  if (references_.size() < 2 || travelled < options_.min_travel || travelled < next_check_) return false;
  return estimate.DistanceTo(references_.front().pose) <= Reach(travelled) || candidate_.has_value();
}

void StartStretchMatcher::FinishRecording() {
  recorded_ = true;
  if (references_.size() < 2) return;
  const size_t k = std::clamp(size_t(std::lround(options_.baseline_offset / options_.spacing)), size_t(1),
                              references_.size() - 1);
  std::vector<double> d;
  for (size_t i = 0; i + k < references_.size(); ++i)
    d.push_back(homing::ShiftedViewDistance(references_[i].image, references_[i + k].image, options_.max_shift).distance);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  scale_ = d[d.size() / 2];
}

std::optional<StretchMatch> StartStretchMatcher::Add(const Panorama& image, const Pose2& estimate, double travelled,
                                                     size_t record) {
  if (!WantsView(travelled, estimate) || image.empty()) return std::nullopt;
  if (!recorded_) {
    if (next_reference_ < 0.0) next_reference_ = travelled;
    if (travelled - options_.begin > options_.length) {
      FinishRecording();
      return std::nullopt;
    }
    references_.push_back({image, estimate});
    next_reference_ += options_.spacing;
    return std::nullopt;
  }
  if (scale_ <= 0.0) return std::nullopt;  // a stretch of identical views tells no place
  next_check_ = travelled + options_.check_spacing;
  std::vector<homing::ShiftedDistance> d;
  d.reserve(references_.size());
  for (const Reference& r : references_) d.push_back(homing::ShiftedViewDistance(r.image, image, options_.max_shift));
  size_t j = 0;
  for (size_t i = 1; i < d.size(); ++i)
    if (d[i].distance < d[j].distance) j = i;
  const double share = d[j].distance / scale_;
  if (best_share_ < 0.0 || share < best_share_) best_share_ = share;
  const bool better = d[j].distance <= options_.accept * scale_ &&
                      (!candidate_ || d[j].distance < candidate_->distance);
  if (better) {
    // Between the nearest reference and its nearer neighbour: the parabola's vertex through the
    // three distances, a fraction of a spacing either way.
    double f = 0.0;
    if (j > 0 && j + 1 < d.size()) {
      const double l = d[j - 1].distance, m = d[j].distance, h = d[j + 1].distance;
      if (l - 2.0 * m + h > 0.0) f = 0.5 * (l - h) / (l - 2.0 * m + h);
    }
    const Pose2& pj = references_[j].pose;
    const Pose2& pn = references_[f >= 0.0 ? std::min(j + 1, d.size() - 1) : j - 1].pose;
    const double a = std::abs(f);
    StretchMatch m;
    m.record = record;
    m.pose = Pose2(pj.x + a * (pn.x - pj.x), pj.y + a * (pn.y - pj.y), WrapAngle(pj.theta - d[j].compass));
    m.reference = int(j);
    m.distance = d[j].distance;
    m.scale = scale_;
    m.travelled = travelled;
    candidate_ = m;
    return std::nullopt;
  }
  if (!candidate_) return std::nullopt;
  matched_ = true;  // no better than the candidate: the body has passed it
  return candidate_;
}

}  // namespace meander::planner
