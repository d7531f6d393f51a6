#include "meander/eval/coverage_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "meander/core/angles.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/panoramic_renderer.hpp"

namespace meander::eval {
namespace {

// Two 3 m x 2.5 m rooms side by side, a wall between them with a 0.8 m door; the dock in the
// left room beside its left wall. The robot knows nothing of the second room.
world::FloorPlan TwoRooms() {
  world::FloorPlan plan = world::MakeRectangleRoom(6.1, 2.5, 2.5, 0.02);
  world::SetCellsInRect(plan, {3.0, 0.0}, {3.1, 2.5}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {3.0, 0.85}, {3.1, 1.65}, world::CellClass::kFree);
  world::RebuildSpans(plan);
  return plan;
}

// The dock in the left room beside its left wall, heading north. Perfect odometry, so that a
// test is about the planner (fast and seed-independent).
CleaningRunConfig PerfectOdometryAtTheLeftWall() {
  CleaningRunConfig c;
  c.dock = Pose2(0.25, 0.3, kPi / 2);
  c.sim.noise.eta_left = c.sim.noise.eta_right = c.sim.noise.epsilon = 0.0;
  c.filter.k_odo = c.filter.k_odo_first_lane = 0.0;
  c.cleaner.part.corrections = false;
  c.cleaner.cleaner.corrections = false;
  c.cleaner.cleaner.max_sim_time = 3 * 3600.0;
  return c;
}

// The first part cleans the left room; only a doorway candidate (a first lane straight on from
// the last lane's nodes, through the door) can reach the right room.
TEST(RunCleaning, TwoRoomsThroughAnEightyCentimetreDoorAreBothEntered) {
  const world::FloorPlan plan = TwoRooms();
  CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
  c.cleaner.candidates.doorway_candidates = true;
  const CleaningRunResult r =
      RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  // The right room's cleanable floor is entered and mostly cleaned.
  size_t right = 0, right_cleaned = 0;
  const auto& g = r.floor.geometry;
  for (size_t i = 0; i < g.size(); ++i) {
    if (!r.floor.cleanable[i] || g.CellCenter(i).x() < 3.2) continue;
    ++right;
    right_cleaned += r.true_cleaned->passes()[i] > 0;
  }
  ASSERT_GT(right, 0u);

  EXPECT_GT(double(right_cleaned) / double(right), 0.5) << "coverage " << r.truth.coverage;
  EXPECT_LE(r.truth.coverage, 1.0);
  // Perfect odometry: the estimate is the truth all along, sampled once a second.
  const LocalizationSummary loc = SummarizeLocalization(r.localization);
  EXPECT_NEAR(double(r.localization.size()), r.sim_time_s / kLocalizationSampleInterval, 2.0);
  EXPECT_LT(loc.max_position_error_m, 1e-3);  // float rounding of the particles only
  EXPECT_EQ(loc.lost_share, 0.0);
  EXPECT_GE(r.parts.size(), 2u);
  EXPECT_TRUE(r.returned_home);
  EXPECT_EQ(r.return_end, "arrived");
  EXPECT_LT(r.dock_error_m, 0.3);

  // The edge pass went round both rooms (through the door and back to the dock) and cleaned the
  // band along the walls that the lanes' ends leave: the cleanable floor within 0.1 m of a wall
  // (measured: 84 % of it; 37 % without the edge pass).
  EXPECT_EQ(r.edge_pass.end, "loop_closed") << r.edge_pass.length_m << " m";
  EXPECT_GT(r.edge_pass.length_m, 16.0);  // both rooms: the centre's loop is 9.6 m in each
  size_t band = 0, band_cleaned = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    if (!r.floor.cleanable[i] || r.floor.obstacle_distance[i] >= kEdgeBand) continue;
    ++band;
    band_cleaned += r.true_cleaned->passes()[i] > 0;
  }
  ASSERT_GT(band, 0u);
  EXPECT_GT(double(band_cleaned) / double(band), 0.75) << band_cleaned << " of " << band;

  // The path by motion adds up to the whole path, the transit by purpose to the transit; no
  // motion alone cleans more than all of them together, and the parts and the edge pass both ran.
  ASSERT_EQ(r.by_motion.size(), 4u);
  double by_motion = 0.0, by_purpose = 0.0;
  for (const MotionShare& m : r.by_motion) {
    by_motion += m.length_m;
    EXPECT_LE(m.cleaned_m2, r.truth.cleaned_m2 + 1e-9) << m.motion;
    EXPECT_GE(m.repeated, 0.0);
    EXPECT_LE(m.repeated, 1.0);
  }
  for (const auto& [purpose, length] : r.transit_by_purpose_m) {
    EXPECT_NE(purpose, "none") << length << " m of transit without a purpose";
    by_purpose += length;
  }
  EXPECT_NEAR(by_motion, r.path_length_m, 1e-6);
  EXPECT_NEAR(by_purpose, r.transit_length_m, 1e-6);
  EXPECT_EQ(r.by_motion[0].motion, "parts");
  EXPECT_GT(r.by_motion[0].cleaned_m2, 5.0);
  EXPECT_EQ(r.by_motion[3].motion, "edge_pass");
  EXPECT_NEAR(r.by_motion[3].length_m, r.edge_pass.length_m, 0.05 * r.edge_pass.length_m);
  EXPECT_GT(r.transit_by_purpose_m.count("to_part"), 0u);  // the second room is a transit away

  // The sweeps ran after the edge pass, and their record adds up.
  EXPECT_TRUE(r.sweeps.end == "fruitless" || r.sweeps.end == "nothing_left" || r.sweeps.end == "max_sweeps" ||
              r.sweeps.end == "time")
      << r.sweeps.end;
  EXPECT_LE(r.sweeps.fruitless, r.sweeps.sweeps);
  EXPECT_GE(r.sweeps.cleaned_m2, 0.0);
  EXPECT_GE(r.sweeps.abandoned_m2, 0.0);
}

// The beams sample a wall only where they end, so the walls of the robot's map have gaps: with
// the rule before session 21 each gap was an exploration goal, and the robot drove from gap to
// gap along walls it had seen (HouseExpo 75555…, one empty room, perfect localisation: 88 m).
// Now an opening narrower than the body opens up nothing, and the door is still found.
TEST(RunCleaning, ExplorationDrivesOnlyToOpeningsTheBodyCouldPass) {
  const world::FloorPlan plan = TwoRooms();
  auto run = [&plan](double opening) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.exploration_opening = opening;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult now = run(0.33), before = run(0.0);
  auto exploring = [](const CleaningRunResult& r) {
    const auto it = r.transit_by_purpose_m.find("exploration");
    return it == r.transit_by_purpose_m.end() ? 0.0 : it->second;
  };
  std::printf("exploration %.1f m (before: %.1f m), coverage %.3f (%.3f), simulated %.0f s (%.0f s)\n", exploring(now),
              exploring(before), now.truth.coverage, before.truth.coverage, now.sim_time_s, before.sim_time_s);
  EXPECT_GT(exploring(before), 5.0);
  EXPECT_LT(exploring(now), 0.5 * exploring(before));
  EXPECT_GT(now.truth.coverage, before.truth.coverage - 0.01);
  EXPECT_TRUE(now.returned_home);
}

// A peg under the range beams (3 cm high: the beams at 5 cm pass over it, the body does not),
// 0.32 m from the right room's north wall: the edge pass bumps into it, and with
// edge_pass_bumps = 3 it ends there, as a pass ends that is wedged among chair legs. The walls
// after it on the loop (the right room's east and south walls, the left room's south wall) are
// then followed by the pass the other way round from the dock (cleaner.edge_reverse).
TEST(RunCleaning, AnEdgePassEndedAtAPegIsCompletedTheOtherWayRoundFromTheDock) {
  world::FloorPlan plan = TwoRooms();
  world::AddBox(plan, "peg", {4.48, 2.14}, {4.52, 2.18}, 0.03);
  auto run = [&plan](bool reverse) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.edge_reverse = reverse;
    c.cleaner.cleaner.edge_pass_bumps = 3;  // the pass ends at the peg (10 bumps to get past it)
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult with = run(true), without = run(false);
  // The band within 0.1 m of the right room's east wall, which the first pass never reached.
  auto east_band = [](const CleaningRunResult& r) {
    size_t band = 0, cleaned = 0;
    const auto& g = r.floor.geometry;
    for (size_t i = 0; i < g.size(); ++i) {
      if (!r.floor.cleanable[i] || r.floor.obstacle_distance[i] >= kEdgeBand || g.CellCenter(i).x() < 5.5) continue;
      ++band;
      cleaned += r.true_cleaned->passes()[i] > 0;
    }
    return band ? double(cleaned) / double(band) : 0.0;
  };
  std::printf("first pass %.1f m, %s; the other way round %.1f m, %s; east band %.2f (without: %.2f), coverage %.3f (%.3f)\n",
              with.edge_pass.length_m, with.edge_pass.end.c_str(), with.edge_pass.reverse_length_m,
              with.edge_pass.reverse_end.c_str(), east_band(with), east_band(without), with.truth.coverage,
              without.truth.coverage);
  // Measured: the first pass ends after 7.8 m at the peg, the other one after 10.8 m at its
  // other side; the east band 0.81 cleaned against 0.29, coverage 98.2 against 95.5 %.
  EXPECT_EQ(with.edge_pass.end, "bumps");
  EXPECT_LT(with.edge_pass.length_m, 12.0);  // it ended at the peg, not round the loop
  EXPECT_EQ(without.edge_pass.reverse_end, "not run");
  EXPECT_NE(with.edge_pass.reverse_end, "not run");
  EXPECT_GT(with.edge_pass.reverse_length_m, 5.0);
  EXPECT_GT(east_band(with), east_band(without) + 0.2);
  EXPECT_TRUE(with.returned_home);
}

// A room the parts never entered (here: behind a 0.45 m door, with neither doorway candidates
// nor explorations): the edge pass goes round both rooms and scans the right one along
// its walls. With parts_after_edge_pass the planner runs parts again on what the belief knows
// then, and the right room's floor beyond the pass's band is cleaned; without it, what the sweeps get.
TEST(RunCleaning, PartsAfterTheEdgePassCleanARoomOnlyThePassEntered) {
  world::FloorPlan plan = world::MakeRectangleRoom(6.1, 2.5, 2.5, 0.02);
  world::SetCellsInRect(plan, {3.0, 0.0}, {3.1, 2.5}, world::CellClass::kOccupied);
  world::SetCellsInRect(plan, {3.0, 1.0}, {3.1, 1.45}, world::CellClass::kFree);  // a 0.45 m door
  world::RebuildSpans(plan);
  auto run = [&plan](bool parts_after) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.candidates.doorway_candidates = false;
    c.cleaner.cleaner.max_explorations = 0;
    c.cleaner.cleaner.parts_after_edge_pass = parts_after;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult with = run(true), without = run(false);
  // The right room's cleanable floor more than 0.4 m from its walls (the pass's band is 0.3 m).
  auto right_interior = [](const CleaningRunResult& r) {
    size_t n = 0, cleaned = 0;
    const auto& g = r.floor.geometry;
    for (size_t i = 0; i < g.size(); ++i) {
      if (!r.floor.cleanable[i] || r.floor.obstacle_distance[i] < 0.4 || g.CellCenter(i).x() < 3.2) continue;
      ++n;
      cleaned += r.true_cleaned->passes()[i] > 0;
    }
    return n ? double(cleaned) / double(n) : 0.0;
  };
  std::printf("right room interior cleaned %.2f (without: %.2f); parts %zu (%zu), after the pass %d (%d), %.2f m^2; coverage %.3f (%.3f)\n",
              right_interior(with), right_interior(without), with.parts.size(), without.parts.size(),
              with.edge_pass.parts_after, without.edge_pass.parts_after, with.edge_pass.parts_after_gain_m2,
              with.truth.coverage, without.truth.coverage);
  // Measured: the interior 1.00 cleaned against 0.59 (the sweeps' share), 12 parts of 4.0 m^2
  // after the pass, coverage 98.6 % against 86.4 %.
  EXPECT_EQ(without.edge_pass.parts_after, -1);
  EXPECT_GE(with.edge_pass.parts_after, 1);
  EXPECT_GT(with.edge_pass.parts_after_gain_m2, 1.0);
  EXPECT_GT(right_interior(with), right_interior(without) + 0.3);
  EXPECT_GT(with.truth.coverage, without.truth.coverage);
  EXPECT_TRUE(with.returned_home);
}

// A room with a sofa against one wall and a table in the middle.
world::FloorPlan RoomWithSofaAndTable() {
  world::FloorPlan plan = world::MakeRectangleRoom(5.0, 3.5, 2.5, 0.02);
  world::SetCellsInRect(plan, {2.0, 1.4}, {3.0, 2.2}, world::CellClass::kOccupied);  // table
  world::SetCellsInRect(plan, {1.2, 2.9}, {3.4, 3.5}, world::CellClass::kOccupied);  // sofa
  world::RebuildSpans(plan);
  return plan;
}

// With first_round_min_gain the parts before the edge pass are only the large ones (each
// predicted at least that much), the small ones come after the pass, which has cleaned the bands
// along the walls and round the furniture by then, so that fewer of them are worth it: fewer
// parts, the same coverage.
// (Measured here: 5 parts against 18, coverage 98.4 against 98.7 %, repeated 76 % both: in one
// furnished room with perfect odometry the transits between the small parts are short.)
TEST(RunCleaning, LargePartsFirstThenTheEdgePassThenTheSmallOnes) {
  const world::FloorPlan plan = RoomWithSofaAndTable();
  auto run = [&plan](double first_round) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.first_round_min_gain = first_round;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult split = run(0.5), single = run(0.0);
  std::printf("split: coverage %.3f repeated %.3f parts %zu (%d after the pass); single round: %.3f %.3f %zu (%d)\n",
              split.truth.coverage, split.truth.repeated, split.parts.size(), split.edge_pass.parts_after,
              single.truth.coverage, single.truth.repeated, single.parts.size(), single.edge_pass.parts_after);
  ASSERT_GE(split.edge_pass.parts_after, 0);
  const size_t before_pass = split.parts.size() - size_t(split.edge_pass.parts_after);
  ASSERT_GE(before_pass, 2u);
  for (size_t i = 1; i < before_pass; ++i)
    EXPECT_GE(split.parts[i].predicted_gain_m2 * split.parts[i].gain_trust, 0.5 - 1e-9) << "part " << i;
  EXPECT_LT(split.parts.size() * 2, single.parts.size());
  EXPECT_GT(split.truth.coverage, single.truth.coverage - 0.01);
  EXPECT_TRUE(split.returned_home);
}

// The band along the walls deferred to the edge pass, and the pass cut short after half a metre
// (as a pass that gets lost or wedged ends early): with edge_defer_band no part ever takes the
// band, and it stays uncleaned; with first_round_defer_band only the parts before the pass leave
// it, and the parts after the pass clean it. Sweeps off, so that the parts alone are compared.
TEST(RunCleaning, ABandDeferredOnlyBeforeTheEdgePassIsCleanedWhenThePassEndsEarly) {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  world::SetCellsInRect(plan, {1.6, 1.2}, {2.4, 1.8}, world::CellClass::kOccupied);  // a table
  world::RebuildSpans(plan);
  auto run = [&plan](double both_rounds, double first_round) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.sweeps = false;
    c.cleaner.cleaner.edge_pass_length = 0.5;
    c.cleaner.cleaner.edge_defer_band = both_rounds;
    c.cleaner.cleaner.first_round_defer_band = first_round;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult none = run(0.0, 0.0), both = run(0.25, 0.0), first = run(0.0, 0.25);
  std::printf("coverage: no deferral %.3f, both rounds %.3f, first round only %.3f; parts %zu / %zu / %zu\n",
              none.truth.coverage, both.truth.coverage, first.truth.coverage, none.parts.size(), both.parts.size(),
              first.parts.size());
  // Measured: 91.8 / 90.7 / 93.1 %, 10 / 5 / 8 parts.
  auto before_pass = [](const CleaningRunResult& r) { return r.parts.size() - size_t(std::max(0, r.edge_pass.parts_after)); };
  // Up to the pass, first-round-only and both-rounds are the same run: fewer parts than without.
  EXPECT_EQ(before_pass(first), before_pass(both));
  EXPECT_LT(before_pass(both), before_pass(none));
  EXPECT_LT(both.truth.coverage, none.truth.coverage);
  EXPECT_GT(first.truth.coverage, both.truth.coverage + 0.01);
  EXPECT_GT(first.truth.coverage, none.truth.coverage - 0.01);
  EXPECT_GE(first.edge_pass.parts_after, 1);
}

// A block in the middle of a room (a bed, a sofa): the edge pass from the dock follows the room's
// walls and never comes near it. With island_passes the cleaner goes round it as well, its rim
// on the left, and cleans the band along it that the lanes' ends leave.
TEST(RunCleaning, AnIslandPassGoesRoundABlockTheEdgePassNeverSaw) {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  world::AddBox(plan, "block", {1.5, 1.2}, {2.7, 1.8}, 0.8);
  auto run = [&plan](int islands) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.island_passes = islands;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult with = run(4), without = run(0);
  // The cleanable band within 0.1 m of the block.
  auto block_band = [](const CleaningRunResult& r) {
    size_t band = 0, cleaned = 0;
    const auto& g = r.floor.geometry;
    for (size_t i = 0; i < g.size(); ++i) {
      const Eigen::Vector2d p = g.CellCenter(i);
      const double dx = std::max({1.5 - p.x(), 0.0, p.x() - 2.7}), dy = std::max({1.2 - p.y(), 0.0, p.y() - 1.8});
      if (!r.floor.cleanable[i] || std::hypot(dx, dy) > kEdgeBand) continue;
      ++band;
      cleaned += r.true_cleaned->passes()[i] > 0;
    }
    return band ? double(cleaned) / double(band) : 0.0;
  };
  std::printf("islands %d (closed %d), %.1f m, %d bumps; block band %.2f (without: %.2f); coverage %.3f (%.3f)\n",
              with.edge_pass.islands, with.edge_pass.island_closed, with.edge_pass.island_length_m,
              with.edge_pass.island_bumps, block_band(with), block_band(without), with.truth.coverage,
              without.truth.coverage);
  // Measured: one loop of 5.6 m, 2 bumps; the band 0.85 cleaned against 0.70 (its first 3.5 cm
  // 0.77 against 0.52), coverage 98.9 against 98.3 %.
  EXPECT_EQ(without.edge_pass.islands, -1);
  EXPECT_EQ(with.edge_pass.islands, 1);  // the block once; the walls were followed
  EXPECT_EQ(with.edge_pass.island_closed, 1);
  EXPECT_GT(with.edge_pass.island_length_m, 3.6);  // round the block's 3.6 m rim at 0.17 m off
  EXPECT_LT(with.edge_pass.island_length_m, 10.0);
  EXPECT_GT(block_band(with), block_band(without) + 0.1);
  EXPECT_GT(block_band(with), 0.8);
  EXPECT_TRUE(with.returned_home);
}

// A clean run takes at least cleaner.homing_outlier_floor of the homing results as outliers,
// whatever the method: the noise model's own share is 0 (its errors are von Mises), but over many
// parts a landmark's cloud drifts from where its view was taken. An explicit
// filter.homing_outlier (0: the paper's eq. 6) is used as given.
TEST(RunCleaning, TheFilterAllowsForOutliersWithTheNoiseModelToo) {
  const world::FloorPlan plan = TwoRooms();
  auto outlier_share = [&](double floor, double explicit_share) {
    CleaningRunConfig c;
    c.dock = Pose2(0.25, 0.3, kPi / 2);
    c.cleaner.cleaner.max_sim_time = 30.0;
    c.cleaner.cleaner.homing_outlier_floor = floor;
    c.filter.homing_outlier = explicit_share;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr).homing_outlier;
  };
  EXPECT_DOUBLE_EQ(outlier_share(0.05, -1.0), 0.05);
  EXPECT_DOUBLE_EQ(outlier_share(0.0, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(outlier_share(0.05, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(outlier_share(0.05, 0.2), 0.2);
}

// A run that does not get home says why: here the time for the way home is used up at once.
TEST(RunCleaning, AWayHomeThatRanOutOfTimeSaysSo) {
  const world::FloorPlan plan = TwoRooms();
  CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
  c.cleaner.cleaner.max_sim_time = 120.0;
  c.cleaner.cleaner.return_time = 0.0;
  const CleaningRunResult r =
      RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  EXPECT_FALSE(r.returned_home);
  EXPECT_EQ(r.return_end, "time");
  EXPECT_GT(r.dock_error_m, 0.3);
}

// The edge pass right after part 0 (cleaner.edge_pass_first): the band along the walls and round
// the furniture is cleaned once before the other parts are chosen, so that none of them is a
// two-lane part chasing it (and a transit to it); every part but part 0 comes after the pass.
TEST(RunCleaning, TheEdgePassFirstLeavesFewerPartsThatRepeatLess) {
  const world::FloorPlan plan = RoomWithSofaAndTable();
  auto run = [&plan](bool pass_first) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.edge_pass_first = pass_first;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult first = run(true), last = run(false);
  std::printf("pass first: coverage %.3f repeated %.3f parts %zu; pass after the parts: %.3f %.3f %zu\n",
              first.truth.coverage, first.truth.repeated, first.parts.size(), last.truth.coverage,
              last.truth.repeated, last.parts.size());
  EXPECT_EQ(first.edge_pass.end, "loop_closed");
  EXPECT_EQ(first.edge_pass.parts_after, int(first.parts.size()) - 1);
  EXPECT_LT(first.parts.size(), last.parts.size());
  EXPECT_LT(first.truth.repeated, last.truth.repeated - 0.03);
  EXPECT_GT(first.truth.coverage, last.truth.coverage - 0.01);
  EXPECT_TRUE(first.returned_home);
}

// cleaner.cell_tour: after the edge pass, the rest of the floor as boustrophedon cells in a
// planned order, one part each. In two empty rooms joined by a door (part 0 cleans the left one,
// the pass goes round both) it repeats less than the usual candidates after the same pass, and
// covers as much (measured: 43 against 61 %, 7 parts against 11).
TEST(RunCleaning, TheCellTourAfterTheEdgePassRepeatsLessInEmptyRooms) {
  {
    const world::FloorPlan plan = TwoRooms();
    auto run = [&plan](bool cells) {
      CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
      c.cleaner.cleaner.edge_pass_first = true;
      c.cleaner.cleaner.cell_tour = cells;
      c.cleaner.cleaner.max_explorations = 0;
      return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
    };
    const CleaningRunResult cells = run(true), usual = run(false);
    std::printf("cell tour: coverage %.3f repeated %.3f parts %zu; usual candidates: %.3f %.3f %zu\n",
                cells.truth.coverage, cells.truth.repeated, cells.parts.size(), usual.truth.coverage,
                usual.truth.repeated, usual.parts.size());
    EXPECT_LT(cells.truth.repeated, usual.truth.repeated);
    EXPECT_GT(cells.truth.coverage, usual.truth.coverage - 0.01);
    EXPECT_TRUE(cells.returned_home);
  }
}

// The edge pass's loop closure (edge_loop_closure) in a run: with exact odometry the pass comes
// back to the very views it started with, the match moves the estimate by no more than its own
// precision, and the pass drawn again at the corrected poses leaves the robot's maps as they were
// drawn live: the belief's coverage within half a point, the truth's the same.
TEST(RunCleaning, TheEdgePassRecognisesItsStartAndRedrawsItselfInPlace) {
  const world::FloorPlan plan = RoomWithSofaAndTable();
  const world::PanoramicRenderer camera(plan, world::RendererOptions{});
  auto run = [&](bool closure) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.edge_pass_first = true;
    c.cleaner.cleaner.edge_loop_closure = closure;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), &camera);
  };
  const CleaningRunResult closed = run(true), open = run(false);
  std::printf("loop closure: matched %d after %.1f m, moved %.3f m %.3f rad, %d references; belief %.4f vs %.4f\n",
              int(closed.edge_pass.loop_closure.matched), closed.edge_pass.loop_closure.match_travel_m,
              closed.edge_pass.loop_closure.correction_m, closed.edge_pass.loop_closure.correction_rad,
              closed.edge_pass.loop_closure.references, closed.belief.coverage, open.belief.coverage);
  EXPECT_EQ(closed.edge_pass.loop_closure.references, 20);
  EXPECT_TRUE(closed.edge_pass.loop_closure.matched);
  EXPECT_GT(closed.edge_pass.loop_closure.match_travel_m, 10.0);  // round the room, not at the start
  EXPECT_LT(closed.edge_pass.loop_closure.correction_m, 0.04);
  EXPECT_LT(closed.edge_pass.loop_closure.correction_rad, 0.03);
  EXPECT_EQ(closed.edge_pass.end, "loop_closed");
  EXPECT_NEAR(closed.belief.coverage, open.belief.coverage, 0.005);
  EXPECT_NEAR(closed.truth.coverage, open.truth.coverage, 0.01);
  EXPECT_EQ(open.edge_pass.loop_closure.references, 0);
}

// cleaner.lane_distance sets a clean run's lanes apart, not part.lane_distance (the paper's
// single-part experiment): one part in an empty room, lanes 0.27 m apart in truth.
TEST(RunCleaning, ThePartsLanesAreTheCleanersLaneDistanceApart) {
  const world::FloorPlan plan = world::MakeRectangleRoom(3.0, 2.5, 2.5, 0.02);
  CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
  c.cleaner.cleaner.lane_distance = 0.27;
  c.cleaner.part.lane_distance = 0.5;  // ignored by clean runs
  c.cleaner.cleaner.max_parts = 1;
  c.cleaner.cleaner.edge_pass = false;
  c.cleaner.cleaner.sweeps = false;
  const CleaningRunResult r = RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  const nlohmann::json map = nlohmann::json::parse(r.topomap_json);
  std::map<int, std::pair<double, int>> lane_x;  // lane -> (sum of true x, nodes)
  for (const auto& n : map["nodes"])
    if (n["part"] == 0) {
      auto& [sum, count] = lane_x[n["lane"].get<int>()];
      sum += n["truth"][0].get<double>();
      ++count;
    }
  ASSERT_GE(lane_x.size(), 5u);
  for (int lane = 1; lane + 1 < int(lane_x.size()); ++lane) {
    const double x0 = lane_x[lane - 1].first / lane_x[lane - 1].second, x1 = lane_x[lane].first / lane_x[lane].second;
    EXPECT_NEAR(std::abs(x1 - x0), 0.27, 0.01) << "lanes " << lane - 1 << " and " << lane;
  }
}

// The planned coverage (cleaner.cell_tour) meets what its map did not have: a box 3 cm high in
// the middle of the room, below the range beams (5 cm) and not below the body (10 cm). The lanes
// planned through it bump into it; the rest of the tour is planned again round the contacts, and
// the floor round the box is still cleaned.
TEST(RunCleaning, APlannedLaneBlockedByAnUnseenObstacleIsReplannedAround) {
  world::FloorPlan plan = world::MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  world::AddBox(plan, "low box", {1.8, 1.2}, {2.3, 1.7}, 0.03);
  CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
  c.cleaner.cleaner.edge_pass_first = true;
  c.cleaner.cleaner.edge_nodes = true;
  c.cleaner.cleaner.cell_tour = true;
  c.cleaner.cleaner.first_part_lanes = 2;
  c.cleaner.cleaner.parts_after_cells = false;
  c.cleaner.cleaner.max_explorations = 0;
  const CleaningRunResult r = RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  ASSERT_TRUE(r.first_plan.has_value());
  ASSERT_GE(r.plans.size(), 2u);
  int deviations = 0;
  for (const planner::PlanRecord& p : r.plans) deviations += p.deviation != planner::PlanDeviation::kNone;
  std::printf("planned: %zu plans, %d after a discrepancy, coverage %.3f, repeated %.3f, collisions %d\n", r.plans.size(),
              deviations, r.truth.coverage, r.truth.repeated, r.collisions);
  EXPECT_GE(deviations, 1);
  EXPECT_EQ(r.plans.back().deviation, planner::PlanDeviation::kNone);  // the last plan was driven to its end
  EXPECT_GT(r.truth.coverage, 0.93);
  EXPECT_TRUE(r.returned_home);
}

// The planned coverage in two empty rooms joined by an 80 cm door: the plan covers both rooms,
// every cell on its tour once, and the run sweeps at least as much as the adjoining parts with a
// shorter path.
TEST(RunCleaning, ThePlannedTourCoversTwoRoomsWithAShorterPathThanAdjoiningParts) {
  const world::FloorPlan plan = TwoRooms();
  auto run = [&plan](bool planned) {
    CleaningRunConfig c = PerfectOdometryAtTheLeftWall();
    c.cleaner.cleaner.edge_pass_first = planned;
    c.cleaner.cleaner.edge_nodes = planned;
    c.cleaner.cleaner.cell_tour = planned;
    c.cleaner.cleaner.first_part_lanes = planned ? 2 : 0;
    c.cleaner.cleaner.parts_after_cells = !planned;
    return RunCleaning(plan, c, 1, NoiseModelHomingFactory(sim::NoiseModelHomingOptions{}), nullptr);
  };
  const CleaningRunResult planned = run(true), adjoining = run(false);
  std::printf("planned: coverage %.3f path %.1f m; adjoining: %.3f %.1f m\n", planned.truth.coverage,
              planned.path_length_m, adjoining.truth.coverage, adjoining.path_length_m);
  ASSERT_TRUE(planned.first_plan.has_value());
  std::set<size_t> seen;
  for (const planner::PlannedStep& st : planned.first_plan->tour) EXPECT_TRUE(seen.insert(st.cell).second);
  std::set<int> rooms;
  for (const planner::PlannedStep& st : planned.first_plan->tour) rooms.insert(planned.first_plan->cells[st.cell].room);
  EXPECT_GE(rooms.size(), 2u);
  EXPECT_GT(planned.truth.coverage, adjoining.truth.coverage - 0.01);
  EXPECT_LT(planned.path_length_m, adjoining.path_length_m);
  EXPECT_TRUE(planned.returned_home);
}

}  // namespace
}  // namespace meander::eval
