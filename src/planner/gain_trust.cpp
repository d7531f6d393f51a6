#include "meander/planner/gain_trust.hpp"

#include <algorithm>

namespace meander::planner {

GainTrust::GainTrust(const std::vector<PartGainOutcome>& outcomes, const GainTrustOptions& options) {
  trust_.fill(1.0);
  if (options.window <= 0 || options.trusted_share <= 0.0) return;
  const double min_trust = std::clamp(options.min_trust, 0.0, 1.0);
  for (size_t k = 0; k < kKinds; ++k) {
    double predicted = 0.0, realised = 0.0;
    int counted = 0;
    for (auto it = outcomes.rbegin(); it != outcomes.rend() && counted < options.window; ++it) {
      if (static_cast<size_t>(it->kind) != k || it->predicted_m2 <= 0.0) continue;
      predicted += it->predicted_m2;
      realised += std::max(0.0, it->realised_m2);
      ++counted;
    }
    if (counted < options.window) continue;
    const double share = realised / predicted;
    trust_[k] = std::clamp(min_trust + (1.0 - min_trust) * share / options.trusted_share, min_trust, 1.0);
  }
}

double GainTrust::Lowest() const { return *std::min_element(trust_.begin(), trust_.end()); }

}  // namespace meander::planner
