#include "meander/planner/transit_planner.hpp"

#include <gtest/gtest.h>

#include "meander/core/random.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::DiskOverKnownFree;
using testing::MakeBelief;
using testing::SetRect;

constexpr double kRadius = 0.165;

// Two 3 m x 3 m rooms side by side, a 0.1 m wall between them with a 0.8 m door at y in [1.1, 1.9].
occupancy::OccupancyGrid2D TwoRooms(bool door_open) {
  auto g = MakeBelief(-0.5, -0.5, 6.6, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {6.1, 3.0});
  SetRect(g, {3.0, -0.1}, {3.1, 3.1}, CellState::kOccupied);
  if (door_open) SetRect(g, {3.0, 1.1}, {3.1, 1.9}, CellState::kFree);
  return g;
}

::testing::AssertionResult PathCollisionFree(const occupancy::OccupancyGrid2D& g, const TransitResult& r) {
  for (size_t i = 1; i < r.path.size(); ++i) {
    const Eigen::Vector2d a = r.path[i - 1], b = r.path[i];
    const int n = std::max(1, int(std::ceil((b - a).norm() / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (double(k) / n);
      if (!DiskOverKnownFree(g, p, kRadius))
        return ::testing::AssertionFailure() << "pose (" << p.x() << ", " << p.y() << ") on segment " << i
                                             << " touches non-free space";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(TransitPlanner, FindsAPathThroughAnEightyCentimetreDoor) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  const TransitPlanner planner;
  for (uint32_t seed : {1u, 2u, 3u}) {
    const TransitResult r = planner.Plan(checker, {1.0, 2.7}, {5.0, 2.7}, seed);
    ASSERT_EQ(r.status, TransitStatus::kExact) << "seed " << seed;
    ASSERT_GE(r.path.size(), 3u);
    EXPECT_EQ(r.path.front(), Eigen::Vector2d(1.0, 2.7));
    EXPECT_EQ(r.path.back(), Eigen::Vector2d(5.0, 2.7));
    EXPECT_TRUE(PathCollisionFree(belief, r)) << "seed " << seed;
    // Through the door the shortest path is about 4.4 m.
    EXPECT_LT(r.length, 6.0) << "seed " << seed;
    EXPECT_NEAR(r.length, PathLength(r.path), 1e-12);
  }
}

TEST(TransitPlanner, EverySeedFindsTheDoorAndStaysCollisionFree) {
  // The planner's own dense check and OMPL's motion validator are the same cell traversal, so no
  // seed may end in invalid_path (simplification shortcuts are pieces of valid segments).
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  const TransitPlanner planner;
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    const TransitResult r = planner.Plan(checker, {1.0, 2.7}, {5.0, 2.7}, seed);
    ASSERT_EQ(r.status, TransitStatus::kExact) << "seed " << seed;
    ASSERT_TRUE(PathCollisionFree(belief, r)) << "seed " << seed;
  }
}

TEST(FootprintChecker, SegmentCheckIsConsistentUnderSubdivision) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  Rng rng(5);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d a(rng.Uniform(0.0, 6.1), rng.Uniform(0.0, 3.0)), b(rng.Uniform(0.0, 6.1), rng.Uniform(0.0, 3.0));
    if (!checker.IsSegmentValid(a, b, 0.04)) continue;
    const double t0 = rng.Uniform(), t1 = rng.Uniform();
    EXPECT_TRUE(checker.IsSegmentValid(a + t0 * (b - a), a + t1 * (b - a), 0.04)) << k;
  }
}

TEST(TransitPlanner, SameSeedSamePath) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  const TransitPlanner planner;
  const TransitResult a = planner.Plan(checker, {0.5, 0.5}, {5.5, 0.5}, 7);
  const TransitResult b = planner.Plan(checker, {0.5, 0.5}, {5.5, 0.5}, 7);
  ASSERT_TRUE(a.ok());
  EXPECT_GT(a.iterations, 0);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(TransitPlanner, ClosedDoorIsNoSolutionNotAnApproximatePath) {
  const auto belief = TwoRooms(false);
  const FootprintChecker checker(belief, kRadius);
  TransitPlannerOptions o;
  o.max_iterations = 1500;
  const TransitResult r = TransitPlanner(o).Plan(checker, {1.0, 2.5}, {5.0, 0.5}, 1);
  EXPECT_EQ(r.status, TransitStatus::kNoSolution);
  EXPECT_TRUE(r.path.empty());
  EXPECT_GT(r.iterations, 0);
}

TEST(TransitPlanner, GoalInAWallOrInUnknownSpaceIsAnInvalidGoal) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  const TransitPlanner planner;
  EXPECT_EQ(planner.Plan(checker, {1.0, 1.0}, {3.05, 0.5}, 1).status, TransitStatus::kInvalidGoal);
  EXPECT_EQ(planner.Plan(checker, {1.0, 1.0}, {6.4, 3.3}, 1).status, TransitStatus::kInvalidGoal);
  EXPECT_EQ(planner.Plan(checker, {-0.3, 1.0}, {1.0, 1.0}, 1).status, TransitStatus::kInvalidStart);
}

TEST(TransitPlanner, StopPredicateEndsTheSearch) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  const TransitResult r = TransitPlanner().Plan(checker, {1.0, 2.7}, {5.0, 2.7}, 1, [] { return true; });
  EXPECT_EQ(r.status, TransitStatus::kNoSolution);
}

TEST(TransitPlanner, StartCloseToAWallIsLeftOnAStraightSegment) {
  const auto belief = TwoRooms(true);
  const FootprintChecker checker(belief, kRadius);
  // 0.18 m from the left wall: the body fits, but not with the transit margin.
  const Eigen::Vector2d start(0.18, 1.5);
  ASSERT_FALSE(checker.IsValid(start, 0.04));
  const TransitResult r = TransitPlanner().Plan(checker, start, {5.0, 1.5}, 3);
  ASSERT_TRUE(r.ok()) << r.status;
  EXPECT_TRUE(PathCollisionFree(belief, r));
}

}  // namespace
}  // namespace meander::planner

namespace meander::planner {
namespace {

// A 6 m x 4 m room with a 2 m x 2.6 m island in the middle (x 2-4, y 0.8-3.4): from (1, 1.5) to
// (5, 1.5) the way below the island is about 4.7 m, the way above about 6.6 m.
occupancy::OccupancyGrid2D RoomWithIsland() {
  auto g = MakeBelief(-0.5, -0.5, 7.0, 5.0, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {6.0, 4.0});
  SetRect(g, {2.0, 0.8}, {4.0, 3.4}, CellState::kOccupied);
  return g;
}

TEST(TransitPlanner, TheGridGuideTakesTheShortWayRoundAnIslandForEverySeed) {
  const auto belief = RoomWithIsland();
  const FootprintChecker checker(belief, kRadius);
  TransitPlannerOptions guided, unguided;
  guided.grid_guide = true;
  unguided.grid_guide = false;
  const TransitPlanner guided_planner(guided), unguided_planner(unguided);
  int long_way = 0;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const TransitResult g = guided_planner.Plan(checker, {1.0, 1.5}, {5.0, 1.5}, seed);
    ASSERT_EQ(g.status, TransitStatus::kExact) << "seed " << seed;
    EXPECT_TRUE(PathCollisionFree(belief, g)) << "seed " << seed;
    EXPECT_LT(g.length, 5.0) << "seed " << seed;
    const TransitResult u = unguided_planner.Plan(checker, {1.0, 1.5}, {5.0, 1.5}, seed);
    ASSERT_EQ(u.status, TransitStatus::kExact) << "seed " << seed;
    EXPECT_LE(g.length, u.length + 1e-9) << "seed " << seed;
    long_way += u.length > 5.5;
  }
  // Without the guide, RRT-Connect goes round the far side for some seeds and shortcuts keep it.
  EXPECT_GT(long_way, 0);
}

// A 6 m x 3 m room; the straight way from (1, 1.5) to (5, 1.5) runs along a band the robot has
// cleaned once (y 1.0-2.0); the floor beside it is not once-cleaned.
TEST(TransitPlanner, WeighedByTheFloorItWouldRepeatTheWayKeepsOffFloorCleanedOnce) {
  auto belief = MakeBelief(-0.5, -0.5, 6.6, 3.6, 0.05, CellState::kUnknown);
  AddRoom(belief, {0.0, 0.0}, {6.0, 3.0});
  const FootprintChecker checker(belief, kRadius);
  const auto& geo = checker.geometry();
  std::vector<float> share(geo.size(), 0.0f);
  for (size_t i = 0; i < share.size(); ++i) {
    const double y = geo.CellCenter(i).y();
    share[i] = y >= 1.0 && y <= 2.0 ? 1.0f : 0.0f;
  }
  TransitPlannerOptions weighed;
  weighed.repeat_weight = 3.0;
  const Eigen::Vector2d from{1.0, 1.5}, to{5.0, 1.5};
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const TransitResult plain = TransitPlanner().Plan(checker, from, to, seed, {}, &share);
    ASSERT_TRUE(plain.ok());
    EXPECT_NEAR(plain.length, 4.0, 1e-9) << "without the weight: the straight segment";
    const TransitResult r = TransitPlanner(weighed).Plan(checker, from, to, seed, {}, &share);
    ASSERT_EQ(r.status, TransitStatus::kExact) << "seed " << seed;
    EXPECT_TRUE(PathCollisionFree(belief, r)) << "seed " << seed;
    EXPECT_LT(WeightedPathCost(r.path, geo, share, 3.0), WeightedPathCost(plain.path, geo, share, 3.0));
    // Out of the band and back: most of the way lies outside it, and no longer than needed.
    double inside = 0.0;
    for (size_t i = 1; i < r.path.size(); ++i) {
      const int n = 100;
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d p = r.path[i - 1] + (r.path[i] - r.path[i - 1]) * ((k + 0.5) / n);
        if (p.y() >= 1.0 && p.y() <= 2.0) inside += (r.path[i] - r.path[i - 1]).norm() / n;
      }
    }
    EXPECT_LT(inside, 1.5) << "seed " << seed;
    EXPECT_LT(r.length, 6.5) << "seed " << seed;
    // The same seed and field give the same path.
    const TransitResult again = TransitPlanner(weighed).Plan(checker, from, to, seed, {}, &share);
    EXPECT_EQ(again.path, r.path);
  }
}

}  // namespace
}  // namespace meander::planner
