#include "meander/eval/part_experiment.hpp"

#include <gtest/gtest.h>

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
  EXPECT_LT(lanedev, 0.04);
  EXPECT_LT(fitdev, 0.02);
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
