#include "meander/occupancy/occupancy_map.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::occupancy {
namespace {

// A synthetic scan: beams every 360/n degrees; a wall x = wall_x (world frame) is hit by beams
// that reach it within max range, the others miss.
RangeScan WallScan(const Pose2& pose, double wall_x, int n, double max_range) {
  RangeScan scan;
  for (int i = 0; i < n; ++i) {
    RangeReading r;
    r.bearing = WrapAngle(kTwoPi * i / n);
    const double a = pose.theta + r.bearing;
    const double c = std::cos(a);
    if (c > 1e-9) {
      const double d = (wall_x - pose.x) / c;
      if (d <= max_range) {
        r.hit = true;
        r.range = d;
      }
    }
    scan.readings.push_back(r);
  }
  return scan;
}

TEST(OccupancyMap, WallAheadIsOccupiedBeamPathFreeUnseenUnknown) {
  OccupancyMap map;
  const Pose2 pose(1.0, 1.0, 0.0);
  // The wall at x = 1.72 (inside a voxel, not on its boundary).
  map.InsertScan(pose, WallScan(pose, 1.72, 36, 1.0));
  ProjectionOptions po;
  const OccupancyGrid2D g = map.Project(po);
  EXPECT_EQ(g.AtPoint({1.72, 1.0}), CellState::kOccupied);
  for (double x = 1.05; x < 1.65; x += 0.05) EXPECT_EQ(g.AtPoint({x, 1.0}), CellState::kFree) << x;
  // Beyond the wall, never seen.
  EXPECT_EQ(g.AtPoint({1.9, 1.0}), CellState::kUnknown);
  // A miss: the beam backwards is free up to max range, unknown beyond.
  EXPECT_EQ(g.AtPoint({0.1, 1.0}), CellState::kFree);
  EXPECT_EQ(g.AtPoint({-0.2, 1.0}), CellState::kUnknown);
  // Between beams far away (10 degrees apart at 0.9 m is 0.16 m) there is unseen space.
  EXPECT_GT(g.Count(CellState::kUnknown), 0u);
  EXPECT_GT(map.Probability(1.72, 1.0, 0.05), 0.5);
  EXPECT_LT(map.Probability(1.3, 1.0, 0.05), 0.5);
  EXPECT_LT(map.Probability(1.3, 1.0, 0.5), 0.0);  // above the band: never observed
}

TEST(OccupancyMap, ScanAtEstimatedPoseIsPlacedInTheRobotFrame) {
  OccupancyMap map;
  // Robot facing +y; a beam at bearing 0 with range 0.5 hits at (2, 2.5).
  const Pose2 pose(2.0, 2.0, kPi / 2);
  RangeScan scan;
  scan.readings.push_back({0.0, 0.5, true});
  map.InsertScan(pose, scan);
  EXPECT_GT(map.Probability(2.01, 2.51, 0.05), 0.5);
  EXPECT_LT(map.Probability(2.01, 2.26, 0.05), 0.5);
  EXPECT_GE(map.Probability(2.01, 2.26, 0.05), 0.0);
}

TEST(OccupancyMap, TraversedDiskIsFreeAndAnOccupiedVoxelStaysWithinOneScan) {
  OccupancyMap map;
  map.MarkTraversed({0.5, 0.5}, 0.165);
  OccupancyGrid2D g = map.Project({});
  EXPECT_EQ(g.AtPoint({0.5, 0.5}), CellState::kFree);
  EXPECT_EQ(g.AtPoint({0.62, 0.5}), CellState::kFree);
  EXPECT_EQ(g.AtPoint({0.75, 0.5}), CellState::kUnknown);
  // Two beams of one scan: one ends in voxel V, the other passes through V; V stays occupied.
  const Pose2 pose(0.0, 0.0, 0.0);
  RangeScan scan;
  scan.readings.push_back({0.0, 0.52, true});
  scan.readings.push_back({0.0, 0.9, true});
  map.InsertScan(pose, scan);
  EXPECT_GT(map.Probability(0.52, 0.01, 0.05), 0.5);
}

TEST(OccupancyMap, ABumperContactIsOccupiedEvenWhereABeamSawFreeSpace) {
  OccupancyMap map;
  // A beam along x saw free space through (0.5, 0.02): a thin leg it missed.
  RangeScan scan;
  scan.readings.push_back({0.0, 0.0, false});
  map.InsertScan(Pose2(0.0, 0.0, 0.0), scan);
  EXPECT_EQ(map.Project({}).AtPoint({0.5, 0.02}), CellState::kFree);
  map.MarkContact({0.5, 0.02});
  map.MarkContact({2.0, 2.0});  // also where nothing was known
  const OccupancyGrid2D g = map.Project({});
  EXPECT_EQ(g.AtPoint({0.5, 0.02}), CellState::kOccupied);
  EXPECT_EQ(g.AtPoint({2.0, 2.0}), CellState::kOccupied);
  EXPECT_EQ(g.AtPoint({0.3, 0.02}), CellState::kFree);  // only the contact's voxel
}

TEST(OccupancyMap, RepeatedObservationsOverrideAnOutlier) {
  OccupancyMap map;
  const Pose2 pose(0.0, 0.0, 0.0);
  RangeScan outlier;
  outlier.readings.push_back({0.0, 0.42, true});
  map.InsertScan(pose, outlier);
  RangeScan clear;
  clear.readings.push_back({0.0, 0.92, true});
  for (int i = 0; i < 5; ++i) map.InsertScan(pose, clear);
  EXPECT_LT(map.Probability(0.42, 0.01, 0.05), 0.5);
  EXPECT_GT(map.Probability(0.92, 0.01, 0.05), 0.5);
}

TEST(OccupancyMap, BinaryEncodingIsDeterministicAndNonEmpty) {
  auto build = [] {
    OccupancyMap map;
    const Pose2 pose(1.0, 1.0, 0.3);
    map.InsertScan(pose, WallScan(pose, 1.6, 24, 1.0));
    return map.EncodeBinary();
  };
  const std::string a = build(), b = build();
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("# Octomap OcTree binary file"), std::string::npos);
}

TEST(OccupancyMap, ProjectOntoACoarserGridKeepsObstacles) {
  OccupancyMap map;
  const Pose2 pose(1.0, 1.0, 0.0);
  map.InsertScan(pose, WallScan(pose, 1.72, 72, 1.0));
  GridGeometry g;
  g.resolution = 0.1;
  g.origin_x = 0.0;
  g.origin_y = 0.0;
  g.width = 30;
  g.height = 20;
  const OccupancyGrid2D grid = map.ProjectOnto(g, 0.0, 0.1);
  EXPECT_EQ(grid.AtPoint({1.75, 1.0}), CellState::kOccupied);
  EXPECT_EQ(grid.AtPoint({1.35, 1.0}), CellState::kFree);
}

}  // namespace
}  // namespace meander::occupancy
