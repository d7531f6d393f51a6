#include "meander/planner/leftover_sweep.hpp"

#include <gtest/gtest.h>

#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::DiskOverKnownFree;
using testing::MakeBelief;

constexpr double kRadius = 0.165;

// A 3 m x 2 m room whose middle the parts cleaned, leaving a strip of `strip` m along every wall.
struct RoomWithStrips {
  occupancy::OccupancyGrid2D belief = MakeBelief(-0.5, -0.5, 3.5, 2.5, 0.05, CellState::kUnknown);
  occupancy::GridGeometry cover_geometry;
  std::unique_ptr<occupancy::PortCoverage> cleaned;

  explicit RoomWithStrips(double strip) {
    AddRoom(belief, {0.0, 0.0}, {3.0, 2.0});
    cover_geometry = belief.geometry;
    cleaned = std::make_unique<occupancy::PortCoverage>(cover_geometry, 0.3);
    // Lanes along x, 0.3 m apart, the port reaching `strip` short of every wall.
    for (double y = strip + 0.15; y <= 2.0 - strip - 0.15 + 1e-9; y += 0.3) {
      cleaned->Break();
      for (double x = strip + 0.15; x <= 3.0 - strip - 0.15 + 1e-9; x += 0.02) cleaned->AddPose({x, y, 0.0});
    }
  }
  // Uncleaned known-free cells within reach of a valid body position (the floor a sweep can get).
  size_t ReachableTargets(const FootprintChecker& checker, double margin, double reach) const {
    const auto& g = belief.geometry;
    size_t n = 0;
    for (size_t i = 0; i < g.size(); ++i) {
      if (belief.cells[i] != CellState::kFree || cleaned->PassesAt(g.CellCenter(i)) > 0) continue;
      const Eigen::Vector2d p = g.CellCenter(i);
      bool ok = false;
      for (double dx = -reach; dx <= reach + 1e-9 && !ok; dx += 0.01)
        for (double dy = -reach; dy <= reach + 1e-9 && !ok; dy += 0.01)
          ok = std::hypot(dx, dy) <= reach && checker.IsValidExact(p + Eigen::Vector2d(dx, dy), margin);
      n += ok;
    }
    return n;
  }
};

// Target cells the path cleans by the disk model, counted on its own (the planner's figure is
// not trusted): every point along the path, every 1 cm.
size_t CleanedByPath(const RoomWithStrips& room, const std::vector<Eigen::Vector2d>& path, double reach) {
  const auto& g = room.belief.geometry;
  std::vector<uint8_t> hit(g.size(), 0);
  auto mark = [&](const Eigen::Vector2d& p) {
    for (size_t i = 0; i < g.size(); ++i)
      if ((g.CellCenter(i) - p).norm() <= reach + 1e-9) hit[i] = 1;
  };
  mark(path.front());
  for (size_t k = 1; k < path.size(); ++k) {
    const double len = (path[k] - path[k - 1]).norm();
    for (double s = 0.01; s < len; s += 0.01) mark(path[k - 1] + (path[k] - path[k - 1]) * (s / len));
    mark(path[k]);
  }
  size_t n = 0;
  for (size_t i = 0; i < g.size(); ++i)
    n += hit[i] && room.belief.cells[i] == CellState::kFree && room.cleaned->PassesAt(g.CellCenter(i)) == 0;
  return n;
}

TEST(LeftoverSweep, SweepsTheStripsAlongTheWallsOfACleanedRoom) {
  const RoomWithStrips room(0.2);
  const FootprintChecker checker(room.belief, kRadius);
  LeftoverSweepOptions o;
  o.max_length = 100.0;
  o.edge_reach = 0.0;  // the port's reach only: the disk model below is then the planner's own
  const SweepPlan plan = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, {}, o);
  ASSERT_TRUE(plan.ok());
  const size_t reachable = room.ReachableTargets(checker, o.margin, o.reach);
  ASSERT_GT(reachable, 300u);  // the 0.2 m strips along 10 m of wall, less what no body reaches
  const size_t cleaned = CleanedByPath(room, plan.path, o.reach);
  EXPECT_GE(double(cleaned), 0.95 * double(reachable)) << cleaned << " of " << reachable;
  EXPECT_NEAR(plan.gain_m2, double(cleaned) * 0.0025, 0.05 * plan.gain_m2);
  // About once round the room at the wall: not a wander over the cleaned middle.
  EXPECT_LT(plan.length_m, 14.0);
  for (const Eigen::Vector2d& p : plan.path) EXPECT_TRUE(DiskOverKnownFree(room.belief, p, kRadius + o.margin));
  for (const Eigen::Vector2d& p : plan.approach) EXPECT_TRUE(DiskOverKnownFree(room.belief, p, kRadius + o.margin));
}

TEST(LeftoverSweep, HugsTheWallCloserThanTheTransitBound) {
  // A strip of 0.05 m along the walls: only a body within a few centimetres of them reaches it.
  const RoomWithStrips room(0.05);
  const FootprintChecker checker(room.belief, kRadius);
  LeftoverSweepOptions o;
  o.max_length = 100.0;
  const SweepPlan plan = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, {}, o);
  ASSERT_TRUE(plan.ok());
  double closest = 1e9;
  for (const Eigen::Vector2d& p : plan.path) closest = std::min({closest, p.x(), p.y(), 3.0 - p.x(), 2.0 - p.y()});
  EXPECT_LE(closest, kRadius + o.margin + 0.03);
  EXPECT_GE(closest, kRadius + o.margin - 1e-9);
}

TEST(LeftoverSweep, NothingLeftGivesNoPlanAndAbandonedPlacesAreLeft) {
  const RoomWithStrips room(0.2);
  const FootprintChecker checker(room.belief, kRadius);
  LeftoverSweepOptions o;
  // Everything abandoned: no targets.
  std::vector<Eigen::Vector2d> abandoned;
  for (double x = 0.025; x <= 3.0; x += 0.05)  // every cell centre of the room
    for (double y = 0.025; y <= 2.0; y += 0.05) abandoned.push_back({x, y});
  EXPECT_FALSE(PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, abandoned, o).ok());
  // The targets a plan names, abandoned, are not planned again.
  const SweepPlan first = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, {}, o);
  ASSERT_TRUE(first.ok());
  ASSERT_FALSE(first.targets.empty());
  EXPECT_NEAR(first.gain_m2, double(first.targets.size()) * 0.0025, 1e-9);
  const SweepPlan second = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, first.targets, o);
  for (const Eigen::Vector2d& t : second.targets)
    for (const Eigen::Vector2d& u : first.targets) ASSERT_GT((t - u).norm(), o.exclusion_radius);
  // A fully cleaned room: nothing to sweep.
  RoomWithStrips clean(0.0);
  for (double y = 0.0; y <= 2.0; y += 0.1) {
    clean.cleaned->Break();
    for (double x = 0.0; x <= 3.0; x += 0.02) clean.cleaned->AddPose({x, y, 0.0});
  }
  EXPECT_FALSE(PlanLeftoverSweep(clean.belief, checker, *clean.cleaned, {1.5, 1.0}, {}, o).ok());
}

TEST(LeftoverSweep, SamePlanForTheSameMaps) {
  const RoomWithStrips room(0.2);
  const FootprintChecker checker(room.belief, kRadius);
  const SweepPlan a = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, {}, {});
  const SweepPlan b = PlanLeftoverSweep(room.belief, checker, *room.cleaned, {1.5, 1.0}, {}, {});
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t k = 0; k < a.path.size(); ++k) EXPECT_EQ(a.path[k], b.path[k]);
}

}  // namespace
}  // namespace meander::planner
