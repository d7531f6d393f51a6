#pragma once
// Min-warping (paper §2; Möller, Krzykawski & Gerstmayr 2010): the search over the movement
// direction α and the orientation change ψ of the current view relative to the snapshot.
//
// Hypothesis (α, ψ): the robot moved from the snapshot position S in direction α (relative to
// the snapshot heading) and turned by ψ (θ_current = θ_snapshot + ψ). A landmark column seen in
// the snapshot at azimuth α + x appears in the current view at azimuth α − ψ + x + y, magnified
// by σ = sin x / sin(x + y) (eq. 1). Each snapshot column contributes the minimum over y of the
// column distance (scale_plane_stack.hpp); the hypothesis with the smallest sum wins.
//
// The paper reads the result as home vector angle β = α − ψ + π and compass ψ, and its particle
// filter uses θ_C = −ψ, θ_H = α − ψ + π (§3.3). Mapping to HomingMeasurement (DESIGN.md §3):
//   home_angle = wrap(α − ψ + π)   direction from the current position toward the snapshot's
//                                  position, in the current robot frame (= the paper's θ_H);
//   compass    = wrap(−ψ)          θ_snapshot − θ_current (= the paper's θ_C).
// Verified against rendered views of known geometry in tests/homing/min_warp_test.cpp.

#include <cstdint>
#include <optional>
#include <vector>

#include "meander/homing/homing_method.hpp"
#include "meander/homing/min_warp_options.hpp"
#include "meander/homing/scale_plane_stack.hpp"

namespace meander::homing {

// The searched hypotheses: `alpha_count` consecutive α steps from `alpha_first` (cyclic), the
// same for ψ. Search order, which breaks ties (the first minimum wins): ψ outer, α inner, each
// from its first step on.
struct SearchWindow {
  int alpha_first = 0, alpha_count = 0;
  int psi_first = 0, psi_count = 0;
};

SearchWindow FullSearchWindow(const MinWarpOptions& options);
// options.search == "predicted" and a prediction: ±window_half_width around the predicted
// α = home_angle − compass − π, ψ = −compass (rounded to the nearest step); otherwise full.
SearchWindow MakeSearchWindow(const MinWarpOptions& options, const std::optional<HomingPrediction>& prediction);

struct MinWarpResult {
  int alpha_index = 0, psi_index = 0;  // best step indices
  double alpha = 0.0, psi = 0.0;       // [rad] in [0, 2π), refined below the step when options.subpixel
  int64_t best_sum = 0;                // sum of the column minima in table units
  double match_value = 0.0;            // best_sum in J² units (pixel values², eq. 2)
  // best_sum / the mean sum over the searched hypotheses, in (0, 1]: how much the best match
  // stands out, independent of the image's contrast and width (1 when nothing stands out).
  double match_ratio = 1.0;
  // Match values [J² units] of every hypothesis, psi-major: table[psi_index * steps_alpha +
  // alpha_index]; NaN where not searched.
  int steps_alpha = 0, steps_psi = 0;
  std::vector<double> table;
};

// The search of §2 over `window` on precomputed distances. options.implementation selects the
// code (reference, portable or fast); all return the same result.
MinWarpResult MinWarp(const ScalePlaneStack& stack, const MinWarpOptions& options, const SearchWindow& window);

// Home angle and compass in DESIGN.md §3's conventions (see the mapping above).
HomingMeasurement ToMeasurement(const MinWarpResult& result);
// Whether the best ψ lies on the first or last step of a window narrower than the full circle.
bool OnWindowEdge(const MinWarpResult& result, const SearchWindow& window);
// The search over `window` as a measurement: ToMeasurement, invalid when
// options.reject_window_edge and the best ψ is on the window's edge.
HomingMeasurement SearchMeasurement(const ScalePlaneStack& stack, const MinWarpOptions& options,
                                    const SearchWindow& window);

// With the images exchanged the snapshot is seen from the current position: its home angle h'
// points from S toward C in the snapshot frame and its compass is c' = −c, so h = h' + π − c'
// and c = −c'. The conversion is its own inverse; it maps predictions and results alike.
HomingPrediction ExchangeViews(const HomingPrediction& p);
HomingMeasurement ExchangeViews(const HomingMeasurement& m);
// Combines the forward result with the exchanged search's result (already mapped back by
// ExchangeViews) as options.exchange says ("better" or "average").
HomingMeasurement CombineExchanged(const HomingMeasurement& forward, const HomingMeasurement& backward,
                                   const std::string& mode);

// Builds the tables and searches, with options.exchange applied. `geometry` may be
// reused across calls.
HomingMeasurement MinWarpHome(const Panorama& snapshot, const Panorama& current, const MinWarpOptions& options,
                              const std::optional<HomingPrediction>& prediction,
                              std::shared_ptr<const MinWarpGeometry> geometry = nullptr);

}  // namespace meander::homing
