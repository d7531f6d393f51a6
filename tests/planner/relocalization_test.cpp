#include "meander/planner/relocalization.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "../homing/testing/circular_room.hpp"
#include "meander/core/angles.hpp"
#include "meander/homing/min_warp_homing.hpp"

namespace meander::planner {
namespace {

using homing::testing::CircularRoom;

topomap::MapNode Node(const Pose2& estimate, std::shared_ptr<const Panorama> image, int part) {
  topomap::MapNode n;
  n.part_id = part;
  n.estimate = estimate;
  n.cloud = localization::ParticleCloud::AtPose(estimate, 10);
  n.view.image = std::move(image);
  return n;
}

// Two rooms of the robot's map: room A's nodes around (0, 0), room B's around (5, 0) (each
// rendered in its own textured room). The robot stands in room A; its estimate says room B.
struct TwoPlaces {
  CircularRoom a{2.0, 7}, b{2.0, 99};
  topomap::TopoMetricMap map;
  TwoPlaces() {
    for (const Pose2& p : {Pose2(-0.4, 0.0, 0.0), Pose2(0.0, 0.3, 1.0), Pose2(0.4, -0.2, -0.5)}) {
      map.AddNode(Node(p, std::make_shared<Panorama>(a.Render(p, 360, 30)), 0));
      const Pose2 in_b(p.x + 5.0, p.y, p.theta);
      map.AddNode(Node(in_b, std::make_shared<Panorama>(b.Render(p, 360, 30)), 1));
    }
  }
};

TEST(Relocalization, TheBestMatchElsewhereInTheMapMovesTheEstimateThere) {
  TwoPlaces w;
  homing::MinWarpHoming homing{homing::MinWarpOptions{}};
  const Pose2 truth(0.1, 0.1, 0.6);
  homing::View here;
  here.image = std::make_shared<Panorama>(w.a.Render(truth, 360, 30));
  const std::vector<PlaceMatch> matches = MatchPlaces(w.map, homing, here, SpacedNodes(w.map, 0.1));
  ASSERT_FALSE(matches.empty());
  const PlaceMatch* best = &matches.front();
  for (const PlaceMatch& m : matches) best = m.ratio < best->ratio ? &m : best;
  EXPECT_EQ(w.map.node(best->node_id).part_id, 0) << "the best match is in the room the robot is in";

  // The signature shortlist keeps the room the robot is in.
  const std::vector<int> shortlist = ShortlistBySignature(w.map, here, SpacedNodes(w.map, 0.1), 3);
  ASSERT_EQ(shortlist.size(), 3u);
  for (int id : shortlist) EXPECT_EQ(w.map.node(id).part_id, 0) << "node " << id;
  EXPECT_EQ(ShortlistBySignature(w.map, here, {4, 1}, 0), (std::vector<int>{4, 1})) << "0: all, as given";

  RelocalizationOptions o;
  const Pose2 lost(5.1, 0.1, 0.6);  // the estimate in room B
  const std::optional<Pose2> found = DecideRelocalization(w.map, matches, lost, o).pose;
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((found->position() - truth.position()).norm(), 0.6) << found->position().transpose();
  EXPECT_LT(std::abs(AngleDiff(found->theta, truth.theta)), 0.15) << "heading from the node's and the compass";

  // An estimate already in room A stays: the best match is near it.
  EXPECT_FALSE(DecideRelocalization(w.map, matches, Pose2(0.1, 0.0, 0.6), o).pose.has_value());
  // No match distinct enough: nothing moves.
  o.max_ratio = 0.05;
  EXPECT_FALSE(DecideRelocalization(w.map, matches, lost, o).pose.has_value());
}

TEST(Relocalization, AMatchNotClearlyBetterThanTheLocalOnesChangesNothing) {
  topomap::TopoMetricMap map;
  map.AddNode(Node(Pose2(0.0, 0.0, 0.0), nullptr, 0));
  map.AddNode(Node(Pose2(3.0, 0.0, 0.0), nullptr, 0));
  RelocalizationOptions o;  // max_ratio 0.6, margin 0.1, local radius 1 m
  const Pose2 est(3.2, 0.0, 0.0);
  EXPECT_FALSE(DecideRelocalization(map, {{0, 0.45, 0.0}, {1, 0.5, 0.0}}, est, o).pose.has_value());
  const std::optional<Pose2> p = DecideRelocalization(map, {{0, 0.35, 0.2}, {1, 0.5, 0.0}}, est, o).pose;
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 0.0, 1e-12);
  EXPECT_NEAR(p->theta, -0.2, 1e-12);  // θ_current = θ_node − θ_C
  // Without any match near the estimate, a distinct match far away is taken.
  EXPECT_TRUE(DecideRelocalization(map, {{0, 0.5, 0.0}}, est, o).pose.has_value());
}

TEST(Relocalization, ValidityWindowForgetsOldResultsAndNeedsEnoughOfThem) {
  HomingValidityWindow w(2.0);
  for (int i = 0; i < 10; ++i) w.Add(0.1 * i, true);
  EXPECT_FALSE(w.ValidShare(1.0, 11).has_value());
  EXPECT_DOUBLE_EQ(*w.ValidShare(1.0, 10), 1.0);
  for (int i = 0; i < 10; ++i) w.Add(2.5 + 0.1 * i, false);
  EXPECT_DOUBLE_EQ(*w.ValidShare(3.5, 5), 0.0) << "the valid results are more than 2 m back";
  // No result at all for 2 m after the last: no node near the estimate any more, none valid.
  EXPECT_FALSE(w.ValidShare(4.0, 11).has_value()) << "too few results, the last 0.6 m back";
  EXPECT_DOUBLE_EQ(*w.ValidShare(5.5, 11), 0.0);
  EXPECT_FALSE(HomingValidityWindow(2.0).ValidShare(10.0, 1).has_value()) << "never any result";
}

TEST(Relocalization, CloudAroundHasTheSpreadAsked) {
  RelocalizationOptions o;
  Rng rng = Rng::ForPurpose(1, "test");
  const localization::ParticleCloud c = CloudAround(Pose2(1.0, 2.0, 3.0), 2000, o, rng);
  ASSERT_EQ(c.size(), 2000);
  const Pose2 m = c.Estimate();
  EXPECT_NEAR(m.x, 1.0, 0.03);
  EXPECT_NEAR(m.y, 2.0, 0.03);
  EXPECT_NEAR(AngleDiff(m.theta, 3.0), 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(c.PositionCovariance()(0, 0)), o.position_spread, 0.03);
}

}  // namespace
}  // namespace meander::planner
