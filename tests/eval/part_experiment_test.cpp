#include "meander/eval/part_experiment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::eval {
namespace {

// The paper's texture room (§5.5: 2.55 m x 4.55 m), start beside the bottom wall.
world::FloorPlan TextureRoom() { return world::MakeRectangleRoom(2.55, 4.55, 8.0, 0.02); }

PartExperimentConfig ShortPart(int lanes) {
  PartExperimentConfig c;
  c.start = {0.3, 0.3, 0.0};
  c.part.max_lanes = lanes;
  return c;
}

TEST(PartExperiment, ShortPartWithNoiseModelHomingKeepsParallelLanes) {
  const world::FloorPlan plan = TextureRoom();
  const PartExperimentConfig config = ShortPart(4);
  double lanedev = 0, fitdev = 0;
  const std::vector<uint64_t> seeds = {1, 2, 3};
  const auto results = RunPartExperiments(plan, config, seeds, NoiseModelHomingFactory({}), nullptr, 1);
  for (const PartRunResult& r : results) {
    EXPECT_EQ(r.lanes, 4) << "seed " << r.seed;
    EXPECT_EQ(r.collisions, 0) << "seed " << r.seed;
    EXPECT_EQ(r.end_reason, "max_lanes") << "seed " << r.seed;
    EXPECT_GE(r.nodes.size(), 4u * 15u) << "seed " << r.seed;
    lanedev += r.measures.lanedev / seeds.size();
    fitdev += r.measures.fitdev / seeds.size();
    std::printf("seed %llu: posdiff %.4f lanedev %.4f fitdev %.4f fitangdev %.4f nodes %zu\n",
                static_cast<unsigned long long>(r.seed), r.measures.posdiff, r.measures.lanedev,
                r.measures.fitdev, r.measures.fitangdev, r.nodes.size());
  }
  // The bounds for 14 lanes over 20 seeds (lanedev <= 0.03 m, fitdev <= 0.015 m) on a
  // short part and 3 seeds (the many-seed run is `meander part`, docs/RESULTS.md).
  EXPECT_LT(lanedev, 0.03);
  EXPECT_LT(fitdev, 0.015);
}

TEST(PartExperiment, ResultsDoNotDependOnTheThreadCount) {
  const world::FloorPlan plan = TextureRoom();
  const PartExperimentConfig config = ShortPart(2);
  const std::vector<uint64_t> seeds = {5, 6, 7};
  const auto one = RunPartExperiments(plan, config, seeds, NoiseModelHomingFactory({}), nullptr, 1);
  const auto two = RunPartExperiments(plan, config, seeds, NoiseModelHomingFactory({}), nullptr, 2);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].measures.posdiff, two[i].measures.posdiff);
    EXPECT_EQ(one[i].true_path.back().x, two[i].true_path.back().x);
  }
  EXPECT_NE(one[0].measures.posdiff, one[1].measures.posdiff);
}

}  // namespace
}  // namespace meander::eval

namespace meander::eval {
namespace {

TEST(PartExperiment, WithoutNoiseThePartDrivesExactParallelLanes) {
  // No wheel noise, perfect homing: the meander of §4.1 exactly — lanes of equal length, 0.3 m
  // apart, straight, nothing hit, and the estimate equal to the truth.
  const world::FloorPlan plan = world::MakeRectangleRoom(2.55, 4.55, 8.0, 0.02);
  PartExperimentConfig c;
  c.start = {0.3, 0.3, 0.0};
  c.sim.noise.eta_left = c.sim.noise.eta_right = c.sim.noise.epsilon = 0.0;
  c.filter.k_odo = c.filter.k_odo_first_lane = 0.0;
  sim::NoiseModelHomingOptions perfect;
  perfect.sigma_home = perfect.sigma_compass = 0.0;
  const PartRunResult r = RunPartExperiment(plan, c, 1, NoiseModelHomingFactory(perfect), nullptr);
  EXPECT_EQ(r.end_reason, "max_lanes");
  EXPECT_EQ(r.lanes, 14);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_LT(r.measures.posdiff, 0.02);  // range noise (0.01 m) on the first lane only
  EXPECT_LT(r.measures.lanedev, 0.01);
  EXPECT_LT(r.measures.fitdev, 0.003);
  EXPECT_LT(r.measures.fitangdev, 0.01);
  // 14 lanes of 0.3 m stack up along y: the last lane's nodes are 13 x 0.3 m above the first.
  EXPECT_NEAR(r.nodes.back().truth.y - r.nodes.front().truth.y, 13 * 0.3, 0.03);
  // Every lane ends before the front of the body comes within 0.3 m of the wall (§8.3).
  for (const NodeRecord& n : r.nodes) {
    if (n.lane == 0) continue;  // lane 0 starts at the dock
    EXPECT_GT(n.truth.x, 0.165 + 0.3 - 0.11);
    EXPECT_LT(n.truth.x, 2.55 - 0.165 - 0.3 + 0.01);
  }
}

TEST(PartExperiment, OdometryOnlyStillDrivesThePlannedMeanderInTheBelief) {
  // §8.1 / Fig. 10: k_odo = 0 and no correction: every particle identical, the estimate is the
  // planned meander, the truth drifts away.
  const world::FloorPlan plan = world::MakeRectangleRoom(10.0, 10.0, 2.5, 0.05);
  PartExperimentConfig c;
  c.start = {7.0, 3.0, kPi / 2};
  c.filter.k_odo = c.filter.k_odo_first_lane = 0.0;
  c.part.corrections = false;
  c.part.max_lanes = 4;
  const PartRunResult r = RunPartExperiment(plan, c, 3, NoiseModelHomingFactory({}), nullptr);
  EXPECT_EQ(r.homing_calls, 0);
  EXPECT_EQ(r.lanes, 4);
  EXPECT_GT(r.measures.posdiff, 0.1);
  for (const NodeRecord& n : r.nodes) {
    EXPECT_NEAR(n.cloud.PositionCovariance().norm(), 0.0, 1e-12);
    EXPECT_NEAR(n.cloud.HeadingSpread(), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace meander::eval

namespace meander::eval {
namespace {

TEST(PartExperiment, CloudSpreadIsRecordedEveryCycleAndShrinksOverALane) {
  // Fig. 15 (§8.3): the cloud grows in the lane switch (compass-only corrections) and is
  // confined again by the homing corrections along the lane.
  const world::FloorPlan plan = world::MakeRectangleRoom(2.55, 4.55, 8.0, 0.02);
  PartExperimentConfig c;
  c.start = {0.3, 0.3, 0.0};
  c.part.max_lanes = 3;
  const PartRunResult off = RunPartExperiment(plan, c, 5, NoiseModelHomingFactory({}), nullptr);
  EXPECT_TRUE(off.spread.empty());  // off by default (sweeps)
  c.keep_spread = true;
  const PartRunResult r = RunPartExperiment(plan, c, 5, NoiseModelHomingFactory({}), nullptr);
  ASSERT_FALSE(r.spread.empty());
  // One entry per cycle, and every stored node flagged in the cycle that stored it.
  EXPECT_EQ(r.spread.back().step, r.cycles);
  EXPECT_LE(r.spread.size(), static_cast<size_t>(r.cycles) + 1);
  size_t nodes = 0;
  for (size_t i = 0; i < r.spread.size(); ++i) {
    const CloudSpread& s = r.spread[i];
    if (i > 0) {
      EXPECT_GE(s.step, r.spread[i - 1].step);
    }
    EXPECT_GE(s.var_x, 0.0);
    EXPECT_GE(s.var_y, 0.0);
    EXPECT_NEAR(s.area, M_PI * std::sqrt(std::max(0.0, s.var_x * s.var_y - s.cov_xy * s.cov_xy)), 1e-12);
    nodes += s.node;
  }
  EXPECT_EQ(nodes, r.nodes.size());
  // Lane 2 starts right after a switch: its cloud then is at least twice as large as its
  // smallest along the lane.
  double first = -1.0, smallest = 1e9;
  for (const CloudSpread& s : r.spread) {
    if (s.lane != 2) continue;
    if (first < 0.0) first = s.area;
    smallest = std::min(smallest, s.area);
  }
  ASSERT_GT(first, 0.0);
  EXPECT_LT(smallest, 0.5 * first);
  // And the cloud stays confined (§8.3): a few centimetres, not decimetres.
  for (const CloudSpread& s : r.spread) EXPECT_LT(std::sqrt(std::max(s.var_x, s.var_y)), 0.1);
}

}  // namespace
}  // namespace meander::eval
