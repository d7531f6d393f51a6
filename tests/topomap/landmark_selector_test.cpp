// Landmark regimes of the paper's §8.2 on the hand-made two-lane map.

#include "meander/topomap/landmark_selector.hpp"

#include <gtest/gtest.h>

#include "meander/core/error.hpp"
#include "topomap_test_util.hpp"

namespace meander::topomap {
namespace {

using localization::HomingCue;
using testing::TwoLaneMap;

std::vector<int> Ids(const std::vector<LandmarkChoice>& c) {
  std::vector<int> ids;
  for (const LandmarkChoice& l : c) {
    EXPECT_EQ(l.cue, HomingCue::kBoth);
    ids.push_back(l.node_id);
  }
  return ids;
}

LandmarkSelector Make(const std::string& regime) {
  LandmarkSelectorOptions o;
  o.regime = regime;
  return LandmarkSelector(o);
}

TEST(LandmarkSelector, ForwardBackwardClosestOnTheSecondLane) {
  const TopoMetricMap map = TwoLaneMap();
  LandmarkSelector s = Make("forward_backward_closest");
  // Driving lane 1 in −x at x = 1.0: closest node 10 (x = 1.0); ahead (smaller x) = 3 back in
  // lane 0's order = node 7; behind = node 13.
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, {1.0, 0.3, kPi})), (std::vector<int>{7, 13, 10}));
}

TEST(LandmarkSelector, ForwardIsDecidedByTheHeadingNotTheLaneOrder) {
  // Driving the third lane (+x, above lane 1) against lane 1 (driven −x): ahead = larger x =
  // smaller index on lane 1.
  const TopoMetricMap map = TwoLaneMap();
  LandmarkSelector s = Make("forward_backward");
  // Closest to x = 1.0 on lane 1 is node 29 (index 9); forward (+x) = index 6 = node 26 (x 1.3).
  EXPECT_EQ(Ids(s.OnLane(map, {0, 1}, {1.0, 0.6, 0.0})), (std::vector<int>{26, 32}));
}

TEST(LandmarkSelector, EndOfLaneSubstitutions) {
  const TopoMetricMap map = TwoLaneMap();
  LandmarkSelector s = Make("forward_backward_closest");
  // Start of lane 1 (x ≈ 1.9, heading −x): the backward node (index 22) is missing → forward
  // (16) instead, used once.
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, {1.88, 0.3, kPi})), (std::vector<int>{16, 19}));
  // End of lane 1 (x ≈ 0.1): forward (index −2) missing → backward (4).
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, {0.1, 0.3, kPi})), (std::vector<int>{4, 1}));
  LandmarkSelector a = Make("alternate");
  EXPECT_EQ(Ids(a.OnLane(map, {0, 0}, {0.1, 0.3, kPi})), (std::vector<int>{4}));  // forward → backward
  EXPECT_EQ(Ids(a.OnLane(map, {0, 0}, {0.1, 0.3, kPi})), (std::vector<int>{4}));  // backward
}

TEST(LandmarkSelector, AlternateFlipsBetweenForwardAndBackward) {
  const TopoMetricMap map = TwoLaneMap();
  LandmarkSelector s = Make("alternate");
  const Pose2 e{1.0, 0.3, kPi};
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, e)), (std::vector<int>{7}));
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, e)), (std::vector<int>{13}));
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, e)), (std::vector<int>{7}));
  s.ResetAlternation();
  EXPECT_EQ(Ids(s.OnLane(map, {0, 0}, e)), (std::vector<int>{7}));
}

TEST(LandmarkSelector, ShortLaneFallsBackToTheClosest) {
  TopoMetricMap map;
  map.AddNode(testing::NodeAt(0, 0, {0.0, 0.0, 0.0}));
  map.AddNode(testing::NodeAt(0, 0, {0.1, 0.0, 0.0}));
  LandmarkSelector fb = Make("forward_backward");
  EXPECT_EQ(Ids(fb.OnLane(map, {0, 0}, {0.1, 0.3, kPi})), (std::vector<int>{1}));
  LandmarkSelector a = Make("alternate");
  EXPECT_EQ(Ids(a.OnLane(map, {0, 0}, {0.0, 0.3, kPi})), (std::vector<int>{0}));
  EXPECT_TRUE(fb.OnLane(map, {0, 5}, {0, 0, 0}).empty());
}

TEST(LandmarkSelector, TurnsUseTheCompassAgainstTheLastNode) {
  const TopoMetricMap map = TwoLaneMap();
  const LandmarkSelector s;
  const std::vector<LandmarkChoice> c = s.InTurn(map, {0, 0});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].node_id, 19);
  EXPECT_EQ(c[0].cue, HomingCue::kCompass);
  EXPECT_TRUE(s.InTurn(map, {2, 0}).empty());
}

TEST(LandmarkSelector, UnknownRegimeIsAnInputError) {
  LandmarkSelectorOptions o;
  o.regime = "closest_only";
  EXPECT_THROW(LandmarkSelector{o}, InputError);
}

}  // namespace
}  // namespace meander::topomap
