#include "meander/topomap/topo_metric_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "topomap_test_util.hpp"

namespace meander::topomap {
namespace {

using testing::NodeAt;
using testing::TwoLaneMap;

TEST(TopoMetricMap, AssignsIdsAndLaneIndices) {
  const TopoMetricMap map = TwoLaneMap();
  ASSERT_EQ(map.size(), 40);
  EXPECT_EQ(map.node(25).lane(), (LaneKey{0, 1}));
  EXPECT_EQ(map.node(25).index_on_lane, 5);
  EXPECT_EQ(map.LaneNodes({0, 0}).size(), 20u);
  EXPECT_TRUE(map.LaneNodes({3, 3}).empty());
  EXPECT_THROW(map.node(40), std::out_of_range);
  EXPECT_EQ(map.Lanes(), (std::vector<LaneKey>{{0, 0}, {0, 1}}));
}

TEST(TopoMetricMap, ClosestOffsetAndEnds) {
  const TopoMetricMap map = TwoLaneMap();
  EXPECT_EQ(map.ClosestOnLane({0, 0}, {1.02, 0.3}), 10);
  EXPECT_EQ(map.ClosestOnLane({0, 1}, {1.02, 0.0}), 29);  // x = 1.0 on lane 1 is index 9
  EXPECT_EQ(map.ClosestOnLane({0, 7}, {0.0, 0.0}), std::nullopt);
  EXPECT_EQ(map.Offset(10, 3), 13);
  EXPECT_EQ(map.Offset(10, -3), 7);
  EXPECT_EQ(map.Offset(18, 3), std::nullopt);  // beyond the lane's end, not onto lane 1
  EXPECT_EQ(map.Offset(21, -3), std::nullopt);
  EXPECT_EQ(map.LastOfLane({0, 0}), 19);
  EXPECT_EQ(map.FirstOfLane({0, 1}), 20);
  EXPECT_EQ(map.LastOfLane({1, 0}), std::nullopt);
}

TEST(TopoMetricMap, NodesNearAPositionAcrossPartsAndDirections) {
  TopoMetricMap map = TwoLaneMap();
  // A second part with lanes running in y, next to the first part's end.
  for (int k = 0; k < 5; ++k) map.AddNode(NodeAt(1, 0, {2.2, 0.1 * k, kPi / 2}));
  const std::vector<int> near = map.NodesWithin({2.0, 0.15}, 0.25);
  ASSERT_FALSE(near.empty());
  bool part0 = false, part1 = false;
  for (int id : near) {
    EXPECT_LE((map.node(id).estimate.position() - Eigen::Vector2d(2.0, 0.15)).norm(), 0.25);
    part0 |= map.node(id).part_id == 0;
    part1 |= map.node(id).part_id == 1;
  }
  EXPECT_TRUE(part0 && part1);
  for (size_t i = 1; i < near.size(); ++i)
    EXPECT_LE((map.node(near[i - 1]).estimate.position() - Eigen::Vector2d(2.0, 0.15)).norm(),
              (map.node(near[i]).estimate.position() - Eigen::Vector2d(2.0, 0.15)).norm());

  // Around (1.0, 0.15): one node per quadrant at most, nearest first: lane 0 below, lane 1 above.
  const std::vector<int> around = map.NodesAround({1.0, 0.15}, 0.5, 4);
  ASSERT_EQ(around.size(), 4u);
  int above = 0, below = 0;
  for (int id : around) (map.node(id).estimate.y > 0.15 ? above : below)++;
  EXPECT_EQ(above, 2);
  EXPECT_EQ(below, 2);
  EXPECT_THROW(map.NodesAround({0, 0}, 1.0, 0), std::invalid_argument);

  // Only lane 1's nodes accepted: the refused lane 0 below hides nothing, so the two lower
  // quadrants are empty and the upper two hold lane 1's nearest nodes, as before.
  const std::vector<int> lane1 =
      map.NodesAround({1.0, 0.15}, 0.5, 4, [](const MapNode& n) { return n.lane_id == 1; });
  ASSERT_EQ(lane1.size(), 2u);
  for (int id : lane1) EXPECT_EQ(map.node(id).lane_id, 1);
  for (int id : around) {
    if (map.node(id).estimate.y > 0.15) {
      EXPECT_NE(std::find(lane1.begin(), lane1.end(), id), lane1.end());
    }
  }
}

}  // namespace
}  // namespace meander::topomap
