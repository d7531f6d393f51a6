#pragma once
// How far the planner can trust the gains it predicts for each kind of candidate, judged by what
// the last parts of that kind really cleaned by the robot's own account (its belief of the
// cleaned floor).
//
// Why: a candidate's gain is the uncleaned belief floor its predicted lanes sweep. When the
// estimate has drifted (an empty 6.5 m x 11 m room, noise model, seed 1: 0.6 m off on average,
// the walls beyond the beams' 1 m reach), the cleaned trails are laid down in frames that disagree
// by decimetres, and between them the belief shows slivers of "uncleaned" floor beside the ends
// and first lanes of earlier parts. Each looks worth a part (0.05-0.3 m^2); the part finds its
// floor cleaned at once (0-0.02 m^2), and the next sliver is chosen: 266 such parts of the kinds
// before_first_lane and lane_ends realised 4-5 % of their predicted gain, 130 minutes of driving
// for no floor (HouseExpo 75555...: 96.9 % with 300 parts against 97.1 % when stopped at 20). On
// the shipped apartments (min-warping, 30 runs) the last 10 parts of a kind never realised less
// than 16 % of their predicted gain; on four of the public plans some kinds fell to 0-5 %.
//
// So the objective credits a candidate with trust x predicted gain, the trust of its kind rising
// linearly from min_trust to 1 as the last `window` parts of that kind realised from 0 to
// `trusted_share` of their predicted gain: at full trust nothing changes; with trust 0.1 only a
// candidate of that kind predicting ten times objective.min_gain is worth a part, and transit
// weighs ten times more against it. Kinds that still realise (the frontier of a room not yet
// cleaned, say) keep their trust.

#include <array>
#include <vector>

#include "meander/planner/part_candidate.hpp"

namespace meander::planner {

struct GainTrustOptions {
  // Parts of a kind looked back over (0: trust always 1, the planner of sessions 1-16).
  int window = 10;
  // Realised share of the predicted gain at and above which a kind's predictions are trusted
  // fully: below the 16 % the shipped apartments' worst 10 parts of a kind reached.
  double trusted_share = 0.15;
  double min_trust = 0.05;  // the smallest trust (0.05: a part must predict 20 x min_gain)

  template <class V>
  void Visit(V& v) {
    v("window", window, 0, 1000, "parts of a kind whose realised share of their predicted gain sets the kind's trust (10; 0: off)");
    v("trusted_share", trusted_share, 0.0, 1.0, "realised share at and above which a kind's predicted gains are taken at face value (0.15)");
    v("min_trust", min_trust, 0.0, 1.0, "smallest factor on predicted gains (0.05)");
  }
};

// One finished part that a candidate proposed: what the planner predicted it would clean, and
// what it cleaned by the belief (both m^2).
struct PartGainOutcome {
  BorderKind kind = BorderKind::kBeyondLastLane;
  double predicted_m2 = 0.0;
  double realised_m2 = 0.0;
};

// The factor in [min_trust, 1] on each kind's predicted gains. A kind with fewer than `window`
// parts (with a prediction) so far: 1.
class GainTrust {
 public:
  GainTrust() { trust_.fill(1.0); }  // full trust in every kind
  GainTrust(const std::vector<PartGainOutcome>& outcomes, const GainTrustOptions& options);
  double For(BorderKind kind) const { return trust_[static_cast<size_t>(kind)]; }
  double Lowest() const;

 private:
  static constexpr size_t kKinds = static_cast<size_t>(BorderKind::kAlongWall) + 1;
  std::array<double, kKinds> trust_{};
};

}  // namespace meander::planner
