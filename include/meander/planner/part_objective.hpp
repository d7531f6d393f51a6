#pragma once
// What the choice of the next part optimises (STYLE.md: OMPL's OptimizationObjective split; issue 5:
// "write the scoring as a small objective of its own, so that it can be compared and replaced").
// Paper §10.1: "planning considers the length of the first lane and the distance from the current
// location to the starting point of the first lane"; §10.4: the planner should keep the
// transition movements small.

#include <algorithm>
#include <memory>

#include "meander/planner/gain_trust.hpp"
#include "meander/planner/part_candidate.hpp"

namespace meander::planner {

class PartObjective {
 public:
  virtual ~PartObjective() = default;
  // Higher is better. transit_length [m]: the robot's path to the candidate's start.
  virtual double Score(const PartCandidate& candidate, double transit_length) const = 0;
  // Whether the candidate is worth a part at all (the run ends when none is).
  virtual bool Worthwhile(const PartCandidate& candidate) const = 0;
};

struct AreaVsTransitOptions {
  // [m^2 per m] cost of one metre of transit in cleaned-area units: the port width, because at
  // the same speed one metre of transit could have cleaned w_port x 1 m (DESIGN.md §5: 0.3).
  double transit_weight = 0.3;
  // [m^2] a candidate gaining less is not worth a part; the run ends when none is (issue 5: "a set
  // minimum area"). The strips along walls and beside furniture that are left after the big
  // parts are mostly this small: 0.05 m^2 is 1 m of a 5 cm strip.
  double min_gain = 0.05;
  // A candidate whose predicted lanes sweep less than this share of new floor (gain / swept) is
  // not worth a part. 0: any share. Measured (docs/RESULTS.md, session 7): 0.4 halves the parts
  // and takes 3-5 points off repeated coverage at the same coverage with perfect localisation,
  // but costs the family apartment 5-6 points with the noise model and min-warping.
  double min_new_share = 0.0;
  // [m^2 per m^2] cost of one square metre of floor the predicted lanes would sweep again
  // (swept_m2 - gain_m2): a second pass is time the robot spends and, by DESIGN.md §5, floor
  // counted as repeated. 0: only the new floor counts. Measured (session 28, with the exploration
  // test of cleaner.exploration_min_unknown, perfect localisation, seeds 1-3): 0.5 and 1 move
  // repeated coverage and coverage by 0-1.5 points either way. Off.
  double repeat_weight = 0.0;

  template <class V>
  void Visit(V& v) {
    v("transit_weight", transit_weight, 0.0, 100.0, "cleaned-area cost of 1 m of transit [m^2/m] (port width 0.3)");
    v("min_gain", min_gain, 0.0, 1000.0, "smallest uncleaned area worth a new part [m^2] (0.05)");
    v("min_new_share", min_new_share, 0.0, 1.0, "smallest share of new floor under a part's predicted lanes worth the part (0)");
    v("repeat_weight", repeat_weight, 0.0, 100.0, "cost of 1 m^2 of floor the predicted lanes would sweep again, in new-floor units (0: off)");
  }
};

// score = trust * gain - repeat_weight * (swept - gain) - transit_weight * transit_length: the net
// area, in m^2. The trust of the
// candidate's kind, in (0, 1], discounts predicted gains the last parts of that kind did not
// realise (gain_trust.hpp); by default 1: as predicted.
class AreaVsTransitObjective : public PartObjective {
 public:
  explicit AreaVsTransitObjective(const AreaVsTransitOptions& options = {}, const GainTrust& trust = {})
      : options_(options), trust_(trust) {}
  double Score(const PartCandidate& c, double transit_length) const override {
    return trust_.For(c.border) * c.gain_m2 - options_.repeat_weight * std::max(0.0, c.swept_m2 - c.gain_m2) -
           options_.transit_weight * transit_length;
  }
  bool Worthwhile(const PartCandidate& c) const override {
    return trust_.For(c.border) * c.gain_m2 >= options_.min_gain && c.gain_m2 >= options_.min_new_share * c.swept_m2;
  }

 private:
  AreaVsTransitOptions options_;
  GainTrust trust_;
};

}  // namespace meander::planner
