#include "meander/planner/gain_trust.hpp"

#include <gtest/gtest.h>

#include "meander/planner/part_objective.hpp"

namespace meander::planner {
namespace {

// n parts of one kind, each predicted 0.2 m^2 and realising `share` of it.
void AddParts(std::vector<PartGainOutcome>& out, BorderKind kind, int n, double share) {
  for (int i = 0; i < n; ++i) out.push_back({kind, 0.2, share * 0.2});
}

PartCandidate Candidate(BorderKind kind, double gain) {
  PartCandidate c;
  c.border = kind;
  c.gain_m2 = gain;
  c.swept_m2 = gain;
  return c;
}

TEST(GainTrust, KindsThatRealiseWhatTheyPredictOrHaveFewPartsAreTrustedFully) {
  std::vector<PartGainOutcome> parts;
  AddParts(parts, BorderKind::kAlongWall, 12, 0.2);   // above the trusted share of 0.15
  AddParts(parts, BorderKind::kLaneEnds, 9, 0.0);     // fruitless, but fewer than the window
  const GainTrust trust(parts, GainTrustOptions{});
  EXPECT_DOUBLE_EQ(trust.For(BorderKind::kAlongWall), 1.0);
  EXPECT_DOUBLE_EQ(trust.For(BorderKind::kLaneEnds), 1.0);
  EXPECT_DOUBLE_EQ(trust.For(BorderKind::kNodeFrontier), 1.0);
  EXPECT_DOUBLE_EQ(trust.Lowest(), 1.0);
}

TEST(GainTrust, TrustFallsWithTheShareTheLastPartsOfAKindRealised) {
  GainTrustOptions o;  // window 10, trusted share 0.15, min trust 0.05
  std::vector<PartGainOutcome> parts;
  AddParts(parts, BorderKind::kBeforeFirstLane, 10, 0.075);  // half the trusted share
  AddParts(parts, BorderKind::kLaneEnds, 10, 0.0);
  const GainTrust trust(parts, o);
  EXPECT_NEAR(trust.For(BorderKind::kBeforeFirstLane), 0.05 + 0.95 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(trust.For(BorderKind::kLaneEnds), 0.05);
  EXPECT_DOUBLE_EQ(trust.For(BorderKind::kAlongWall), 1.0);
  EXPECT_DOUBLE_EQ(trust.Lowest(), 0.05);
}

TEST(GainTrust, OnlyTheLastWindowOfPartsCounts) {
  std::vector<PartGainOutcome> parts;
  AddParts(parts, BorderKind::kLaneEnds, 20, 0.0);
  AddParts(parts, BorderKind::kAlongWall, 5, 1.0);  // other kinds in between do not count
  AddParts(parts, BorderKind::kLaneEnds, 10, 0.3);  // the kind realises again
  // Over all 30 lane-end parts the share would be 0.1, and the trust 0.68.
  EXPECT_DOUBLE_EQ(GainTrust(parts, GainTrustOptions{}).For(BorderKind::kLaneEnds), 1.0);
  GainTrustOptions longer;
  longer.window = 30;
  EXPECT_NEAR(GainTrust(parts, longer).For(BorderKind::kLaneEnds), 0.05 + 0.95 * 0.1 / 0.15, 1e-12);
  GainTrustOptions off;
  off.window = 0;
  EXPECT_DOUBLE_EQ(GainTrust(std::vector<PartGainOutcome>(20, {BorderKind::kLaneEnds, 0.2, 0.0}), off).For(BorderKind::kLaneEnds), 1.0);
}

TEST(GainTrust, TheObjectiveTakesADistrustedKindOnlyForLargeGainsAndWeighsItsTransitMore) {
  std::vector<PartGainOutcome> parts;
  AddParts(parts, BorderKind::kLaneEnds, 10, 0.0);  // trust 0.05
  const GainTrust trust(parts, GainTrustOptions{});
  const AreaVsTransitObjective objective(AreaVsTransitOptions{}, trust);  // min_gain 0.05, transit 0.3 m^2/m
  EXPECT_FALSE(objective.Worthwhile(Candidate(BorderKind::kLaneEnds, 0.3)));   // a sliver: 0.015 expected
  EXPECT_TRUE(objective.Worthwhile(Candidate(BorderKind::kLaneEnds, 1.2)));    // a room's worth: 0.06
  EXPECT_TRUE(objective.Worthwhile(Candidate(BorderKind::kNodeFrontier, 0.3))); // another kind: as predicted
  // At the same transit, 1 m^2 of a distrusted kind loses to 0.35 m^2 of a trusted one, which
  // it beats when every kind is trusted.
  EXPECT_LT(objective.Score(Candidate(BorderKind::kLaneEnds, 1.0), 1.0),
            objective.Score(Candidate(BorderKind::kNodeFrontier, 0.35), 1.0));
  const AreaVsTransitObjective trusting(AreaVsTransitOptions{});
  EXPECT_GT(trusting.Score(Candidate(BorderKind::kLaneEnds, 1.0), 1.0),
            trusting.Score(Candidate(BorderKind::kNodeFrontier, 0.35), 1.0));
  EXPECT_TRUE(trusting.Worthwhile(Candidate(BorderKind::kLaneEnds, 0.3)));
}

}  // namespace
}  // namespace meander::planner
