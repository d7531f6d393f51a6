#include "meander/planner/part_candidate_generator.hpp"

#include <gtest/gtest.h>

#include <map>

#include "meander/core/angles.hpp"
#include "meander/planner/edge_band.hpp"
#include "meander/planner/part_ranking.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::DiskOverKnownFree;
using testing::MakeBelief;

constexpr double kRadius = 0.165;

// The defaults without wall candidates (they have a test of their own).
PartCandidateOptions NoWallCandidates() {
  PartCandidateOptions o;
  o.wall_candidates = false;
  return o;
}

// A part of meander lanes at y = y0, y0 + 0.3, ... from x0 to x1, driven back and forth, nodes
// every 0.1 m; its port coverage (estimated = true here) goes into `cleaned`.
PlannerPart MakePart(int part_id, double x0, double x1, double y0, int lanes, occupancy::PortCoverage& cleaned,
                     int* next_id) {
  PlannerPart part;
  part.part_id = part_id;
  for (int k = 0; k < lanes; ++k) {
    PlannerLane lane;
    lane.lane_id = k;
    const double y = y0 + 0.3 * k;
    const bool forward = k % 2 == 0;
    const int n = int(std::round((x1 - x0) / 0.1));
    for (int i = 0; i <= n; ++i) {
      const double x = forward ? x0 + 0.1 * i : x1 - 0.1 * i;
      lane.nodes.push_back({(*next_id)++, {x, y}});
    }
    for (int i = 0; i <= 10 * n; ++i) {
      const double x = forward ? x0 + 0.01 * i : x1 - 0.01 * i;
      cleaned.AddPose({x, y, forward ? 0.0 : kPi});
    }
    cleaned.Break();
    part.lanes.push_back(lane);
  }
  return part;
}

struct Scene {
  occupancy::OccupancyGrid2D belief;
  std::unique_ptr<FootprintChecker> checker;
  std::unique_ptr<occupancy::PortCoverage> cleaned;
  PlanningView view;
};

// A 6 m x 4 m room, all known free, one cleaned part of 4 lanes (y 1.35 .. 2.25, x 1.5 .. 4.5).
Scene RoomWithOnePart() {
  Scene s;
  s.belief = MakeBelief(-0.5, -0.5, 6.5, 4.5, 0.05, CellState::kUnknown);
  AddRoom(s.belief, {0.0, 0.0}, {6.0, 4.0});
  s.checker = std::make_unique<FootprintChecker>(s.belief, kRadius);
  s.cleaned = std::make_unique<occupancy::PortCoverage>(s.belief.geometry, 0.3);
  int id = 0;
  s.view.parts.push_back(MakePart(0, 1.5, 4.5, 1.35, 4, *s.cleaned, &id));
  s.view.belief = &s.belief;
  s.view.checker = s.checker.get();
  s.view.cleaned = s.cleaned.get();
  return s;
}

// A lane cleaned across the floor beyond the part's last lane (x = 3, y 2.4 .. 3.9): a part that
// starts beyond the last lane runs into it.
TEST(PartCandidateGenerator, PredictedLanesEndAtCleanedFloorWhereThePartsWould) {
  Scene s = RoomWithOnePart();
  for (int i = 0; i <= 150; ++i) s.cleaned->AddPose({3.0, 2.4 + 0.01 * i, kPi / 2});
  s.cleaned->Break();
  s.view.cleaned_stop.share = 0.8;  // MeanderPartOptions' defaults: 0.3 m ahead, 0.15 m wide
  PartCandidateOptions o = NoWallCandidates();
  o.frontier_candidates = false;
  auto beyond_eastward = [&](const PartCandidateOptions& opts) {
    for (const PartCandidate& c : PartCandidateGenerator(opts).Generate(s.view))
      if (c.border == BorderKind::kBeyondLastLane && std::cos(c.start.theta) > 0.5) return c;
    ADD_FAILURE() << "no candidate beyond the last lane, driven +x";
    return PartCandidate{};
  };
  o.predict_cleaned_stops = false;
  const PartCandidate runs_on = beyond_eastward(o);
  o.predict_cleaned_stops = true;
  const PartCandidate stops = beyond_eastward(o);
  ASSERT_FALSE(runs_on.predicted_lanes.empty());
  ASSERT_FALSE(stops.predicted_lanes.empty());
  // Without the rule the first lane runs over the cleaned lane to the border's end (x 4.65).
  EXPECT_GT(runs_on.predicted_lanes[0].second.x(), 4.5);
  // With it, it ends where 80 % of the strip 0.05-0.35 m ahead is cleaned: the strip reaches the
  // cleaned band (x >= 2.85) at about x = 2.5 + 0.06.
  EXPECT_LT(stops.predicted_lanes[0].second.x(), 2.85 - 0.05);
  EXPECT_GT(stops.predicted_lanes[0].second.x(), 2.85 - 0.4);
  // Every later lane ends before the cleaned band too, and the gain is what lies before it.
  for (const auto& [a, b] : stops.predicted_lanes) EXPECT_LT(std::max(a.x(), b.x()), 2.85) << a.transpose();
  EXPECT_LT(stops.gain_m2, runs_on.gain_m2 - 1.0);
  EXPECT_GT(stops.gain_m2, 0.5);
}

TEST(PartCandidateGenerator, RoomWithOneCleanedPartYieldsACandidateAlongEachUncleanedBorder) {
  const Scene s = RoomWithOnePart();
  PartCandidateOptions o;
  o.wall_candidates = false;  // tested on their own below
  o.frontier_candidates = false;  // the four straight borders only
  const auto cands = PartCandidateGenerator(o).Generate(s.view);
  std::map<BorderKind, std::vector<PartCandidate>> by_border;
  for (const auto& c : cands) by_border[c.border].push_back(c);
  ASSERT_EQ(by_border.size(), 4u);
  for (const auto& [kind, list] : by_border) {
    ASSERT_EQ(list.size(), 2u) << ToString(kind);  // one stretch, driven either way
    for (const auto& c : list) {
      EXPECT_GT(c.gain_m2, 1.0) << c;
      EXPECT_TRUE(DiskOverKnownFree(s.belief, c.start.position(), kRadius)) << c;
      EXPECT_FALSE(c.border_node_ids.empty()) << c;
      EXPECT_GE(c.first_lane_length, 0.6) << c;
    }
  }
  // Past the last lane (y = 2.25): the first lane runs at y = 2.55, along x, lanes step to +y.
  for (const auto& c : by_border[BorderKind::kBeyondLastLane]) {
    EXPECT_NEAR(c.start.y, 2.55, 1e-9);
    EXPECT_NEAR(std::abs(std::cos(c.start.theta)), 1.0, 1e-9);
    EXPECT_NEAR(c.first_lane_length, 3.3, 0.06);  // 3 m of border nodes + 0.15 m each side
    EXPECT_EQ(c.border_lane_id, 3);
    EXPECT_EQ(c.border_node_ids.size(), 31u);
    const double left_y = -std::sin(c.start.theta) * 0 + std::cos(c.start.theta);  // y of the left normal
    EXPECT_GT(c.side * left_y, 0.0) << c;  // further lanes toward +y
    // The predicted part fills the room above: lanes at 2.55 .. 3.75 would fit the body (5), the
    // conservative clearance (one cell diagonal) may drop the last one.
    EXPECT_GE(c.predicted_lanes.size(), 4u) << c;
    EXPECT_LE(c.predicted_lanes.size(), 5u) << c;
  }
  // Before the first lane (y = 1.35): at y = 1.05.
  for (const auto& c : by_border[BorderKind::kBeforeFirstLane]) EXPECT_NEAR(c.start.y, 1.05, 1e-9);
  // Across the lane ends: lanes perpendicular to the part's, at x = 1.2 and x = 4.8.
  for (const auto& c : by_border[BorderKind::kLaneStarts]) {
    EXPECT_NEAR(c.start.x, 1.2, 1e-9);
    EXPECT_NEAR(std::abs(std::sin(c.start.theta)), 1.0, 1e-9);
    EXPECT_EQ(c.border_node_ids.size(), 4u);  // one end node per lane
    EXPECT_FALSE(c.border_lane_id.has_value());
  }
  for (const auto& c : by_border[BorderKind::kLaneEnds]) EXPECT_NEAR(c.start.x, 4.8, 1e-9);
}

TEST(PartCandidateGenerator, AnIrregularPartOfShortLanesStillYieldsFrontierCandidates) {
  Scene s;
  s.belief = MakeBelief(-0.5, -0.5, 6.5, 4.5, 0.05, CellState::kUnknown);
  AddRoom(s.belief, {0.0, 0.0}, {6.0, 4.0});
  s.checker = std::make_unique<FootprintChecker>(s.belief, kRadius);
  s.cleaned = std::make_unique<occupancy::PortCoverage>(s.belief.geometry, 0.3);
  // A staircase: lanes of 0.3 m, each shifted 0.3 m along: no straight border is 0.6 m long.
  PlannerPart part;
  int id = 0;
  for (int k = 0; k < 6; ++k) {
    PlannerLane lane;
    lane.lane_id = k;
    const double x0 = 1.0 + 0.3 * k, y = 1.0 + 0.3 * k;
    for (int i = 0; i <= 3; ++i) lane.nodes.push_back({id++, {x0 + 0.1 * i, y}});
    for (int i = 0; i <= 30; ++i) s.cleaned->AddPose({x0 + 0.01 * i, y, 0.0});
    s.cleaned->Break();
    part.lanes.push_back(lane);
  }
  s.view.parts.push_back(part);
  s.view.belief = &s.belief;
  s.view.checker = s.checker.get();
  s.view.cleaned = s.cleaned.get();
  PartCandidateOptions o;
  o.wall_candidates = false;  // tested on their own below
  o.frontier_candidates = false;
  EXPECT_TRUE(PartCandidateGenerator(o).Generate(s.view).empty());
  const auto cands = PartCandidateGenerator(NoWallCandidates()).Generate(s.view);
  ASSERT_FALSE(cands.empty());
  for (const auto& c : cands) {
    EXPECT_EQ(c.border, BorderKind::kNodeFrontier);
    EXPECT_GE(c.first_lane_length, 0.6 - 1e-9) << c;
    EXPECT_FALSE(c.border_node_ids.empty()) << c;
    EXPECT_EQ(s.cleaned->PassesAt(c.start.position()), 0) << c;
    EXPECT_TRUE(DiskOverKnownFree(s.belief, c.start.position(), kRadius)) << c;
  }
}

TEST(PartCandidateGenerator, PredictedLanesAreNeverLongerThanTheLaneBefore) {
  Scene s = RoomWithOnePart();
  // An obstacle box above the part's right half shortens the later lanes.
  testing::SetRect(s.belief, {3.5, 3.2}, {4.2, 3.6}, CellState::kOccupied);
  s.checker = std::make_unique<FootprintChecker>(s.belief, kRadius);
  s.view.checker = s.checker.get();
  const auto cands = PartCandidateGenerator(NoWallCandidates()).Generate(s.view);
  ASSERT_FALSE(cands.empty());
  for (const auto& c : cands) {
    for (size_t k = 1; k < c.predicted_lanes.size(); ++k) {
      const double prev = (c.predicted_lanes[k - 1].second - c.predicted_lanes[k - 1].first).norm();
      const double cur = (c.predicted_lanes[k].second - c.predicted_lanes[k].first).norm();
      EXPECT_LE(cur, prev + 1e-9) << c << " lane " << k;
      // Lane k starts where lane k-1 ended (one lane distance across).
      EXPECT_NEAR((c.predicted_lanes[k].first - c.predicted_lanes[k - 1].second).norm(), 0.3, 1e-9);
    }
  }
}

TEST(PartCandidateGenerator, BordersAgainstWallsGiveNoCandidate) {
  Scene s;
  s.belief = MakeBelief(-0.5, -0.5, 3.5, 2.5, 0.05, CellState::kUnknown);
  AddRoom(s.belief, {0.0, 0.0}, {3.0, 1.8});
  s.checker = std::make_unique<FootprintChecker>(s.belief, kRadius);
  s.cleaned = std::make_unique<occupancy::PortCoverage>(s.belief.geometry, 0.3);
  int id = 0;
  // Lanes y = 0.2 .. 1.7 from x = 0.2 to 2.8: the whole room.
  s.view.parts.push_back(MakePart(0, 0.2, 2.8, 0.2, 6, *s.cleaned, &id));
  s.view.belief = &s.belief;
  s.view.checker = s.checker.get();
  s.view.cleaned = s.cleaned.get();
  const auto cands = PartCandidateGenerator(NoWallCandidates()).Generate(s.view);
  EXPECT_TRUE(cands.empty()) << cands.size() << " candidates, first " << (cands.empty() ? PartCandidate{} : cands[0]);
  const TransitCostMap costs(*s.checker, {2.8, 1.7}, 0.04);
  EXPECT_TRUE(RankCandidates(cands, costs, AreaVsTransitObjective()).empty());
}

// A tiny part in the corner of a room, under a shelf that leaves its borders no room: no border
// candidate (doorway lanes aside) is worth a part, but the free floor beyond must still give one
// (issue 5: the run must not end after a tiny first part while reachable floor remains).
TEST(PartCandidateGenerator, FreeFloorCandidatesReachFloorNoBorderCandidateReaches) {
  Scene s;
  s.belief = MakeBelief(-0.5, -0.5, 6.5, 4.5, 0.05, CellState::kUnknown);
  AddRoom(s.belief, {0.0, 0.0}, {6.0, 4.0});
  testing::SetRect(s.belief, {0.0, 0.75}, {1.2, 0.85}, CellState::kOccupied);
  s.checker = std::make_unique<FootprintChecker>(s.belief, kRadius);
  s.cleaned = std::make_unique<occupancy::PortCoverage>(s.belief.geometry, 0.3);
  int id = 0;
  s.view.parts.push_back(MakePart(0, 0.2, 0.6, 0.2, 2, *s.cleaned, &id));
  s.view.belief = &s.belief;
  s.view.checker = s.checker.get();
  s.view.cleaned = s.cleaned.get();
  PartCandidateOptions o;
  o.doorway_candidates = false;
  o.wall_candidates = false;  // free-floor candidates only (wall candidates: their own test)
  const PartCandidateGenerator gen(o);
  const TransitCostMap costs(*s.checker, {0.6, 0.5}, 0.04);
  EXPECT_TRUE(RankCandidates(gen.Generate(s.view), costs, AreaVsTransitObjective()).empty());
  const auto free = gen.GenerateFreeFloor(s.view);
  ASSERT_FALSE(free.empty());
  double best = 0.0;
  for (const auto& c : free) {
    EXPECT_EQ(c.border, BorderKind::kFreeFloor);
    EXPECT_GE(c.first_lane_length, 0.6 - 1e-9) << c;
    EXPECT_GT(c.gain_m2, 0.0) << c;
    EXPECT_TRUE(DiskOverKnownFree(s.belief, c.start.position(), kRadius)) << c;
    // Along the part's axes (x and y).
    EXPECT_NEAR(std::sin(2.0 * c.start.theta), 0.0, 1e-9) << c;
    best = std::max(best, c.gain_m2);
  }
  EXPECT_GT(best, 5.0);  // a good share of the 24 m^2 room
  EXPECT_FALSE(RankCandidates(free, costs, AreaVsTransitObjective()).empty());
  // Everything cleaned: nothing worth a part is left (the run can end).
  for (double y = 0.15; y < 4.0; y += 0.1) {
    for (double x = 0.0; x < 6.0; x += 0.05) s.cleaned->AddPose({x, y, 0.0});
    s.cleaned->Break();
  }
  EXPECT_TRUE(RankCandidates(gen.GenerateFreeFloor(s.view), costs, AreaVsTransitObjective()).empty());
}

TEST(PartCandidateGenerator, WallCandidatesRunAlongEachUncleanedWallCloseToIt) {
  Scene s = RoomWithOnePart();
  PartCandidateOptions o;
  o.frontier_candidates = false;
  const auto cands = PartCandidateGenerator(o).GenerateFreeFloor(s.view);
  // Which of the room's four walls (x = 0, x = 6, y = 0, y = 4) got a candidate along it.
  std::map<int, int> walls;
  for (const auto& c : cands) {
    if (c.border != BorderKind::kAlongWall) continue;
    const Eigen::Vector2d p = c.start.position();
    const double gaps[4] = {p.x(), 6.0 - p.x(), p.y(), 4.0 - p.y()};
    // The wall it runs along: of the two parallel to its heading, the nearer.
    const bool along_y = std::abs(std::cos(c.start.theta)) < 1e-9;
    ASSERT_TRUE(along_y || std::abs(std::sin(c.start.theta)) < 1e-9) << c;
    const int w = along_y ? (gaps[0] < gaps[1] ? 0 : 1) : (gaps[2] < gaps[3] ? 2 : 3);
    // The body within lane_margin + wall_gap (+ a cell) of the wall.
    EXPECT_LE(gaps[w] - kRadius, o.lane_margin + o.wall_gap + 0.05 + 1e-9) << c;
    EXPECT_GE(gaps[w] - kRadius, o.lane_margin - 1e-9) << c;
    // Further lanes step away from the wall: the second predicted lane is further from it.
    if (c.predicted_lanes.size() >= 2) {
      const Eigen::Vector2d q = c.predicted_lanes[1].first;
      const double g2[4] = {q.x(), 6.0 - q.x(), q.y(), 4.0 - q.y()};
      EXPECT_GT(g2[w], gaps[w]) << c;
    }
    const Eigen::Vector2d left(-std::sin(c.start.theta), std::cos(c.start.theta));
    const Eigen::Vector2d away = w == 0 ? Eigen::Vector2d(1, 0) : w == 1 ? Eigen::Vector2d(-1, 0) : w == 2 ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(0, -1);
    EXPECT_GT(c.side * left.dot(away), 0.0) << c;  // the side of further lanes is away from the wall
    EXPECT_GT(c.gain_m2, 0.0) << c;
    ++walls[w];
  }
  EXPECT_EQ(walls.size(), 4u);
  // A wall whose strip is already cleaned gets none: clean along y = 0.2 (the port reaches the wall).
  for (double x = 0.2; x < 5.8; x += 0.02) s.cleaned->AddPose({x, 0.2, 0.0});
  s.cleaned->Break();
  for (const auto& c : PartCandidateGenerator(o).GenerateFreeFloor(s.view))
    if (c.border == BorderKind::kAlongWall && std::abs(std::sin(c.start.theta)) < 1e-9) {
      EXPECT_GT(c.start.y, 0.4) << c;  // none along the y = 0 wall
    }
}

TEST(PartCandidateGenerator, FloorLeftToTheEdgePassIsNoGain) {
  // The band along the room's walls (EdgePassBand) is deferred to the edge pass: a candidate
  // along a wall gains only its lanes' floor beyond the band, one in the open keeps its gain.
  Scene s = RoomWithOnePart();
  PartCandidateOptions o;
  o.frontier_candidates = false;
  const PartCandidateGenerator gen(o);
  const auto before = gen.GenerateFreeFloor(s.view);
  const std::vector<uint8_t> band = EdgePassBand(s.belief, 0.25);
  // The band: cells near the walls, none in the middle of the room.
  int c = 0, r = 0;
  s.belief.geometry.CellOf(3.0, 0.8, &c, &r);
  EXPECT_FALSE(band[s.belief.geometry.Index(c, r)]);
  s.belief.geometry.CellOf(3.0, 0.15, &c, &r);
  EXPECT_TRUE(band[s.belief.geometry.Index(c, r)]);
  s.view.deferred = &band;
  const auto after = gen.GenerateFreeFloor(s.view);
  ASSERT_EQ(before.size(), after.size());
  int walls = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_LE(after[i].gain_m2, before[i].gain_m2 + 1e-12) << after[i];
    if (after[i].border == BorderKind::kAlongWall) {
      ++walls;
      // The first lane, body 0.19-0.25 m from the wall, sweeps the band: at least 0.1 m^2 less.
      EXPECT_LT(after[i].gain_m2, before[i].gain_m2 - 0.1) << after[i];
    }
  }
  EXPECT_GT(walls, 0);
}

// The room with one part and a cleaned strip along the y = 0 wall (lane ends of an earlier part,
// say): free-floor candidates beside it, whose predicted lanes sweep floor of which only part is new.
std::vector<PartCandidate> CandidatesBesideACleanedStrip(Scene& s) {
  for (double x = 0.2; x < 5.8; x += 0.02) s.cleaned->AddPose({x, 0.25, 0.0});
  s.cleaned->Break();
  PartCandidateOptions o;
  o.frontier_candidates = false;
  return PartCandidateGenerator(o).GenerateFreeFloor(s.view);
}

TEST(PartRanking, APartThatWouldMostlySweepCleanedFloorIsNotWorthIt) {
  Scene s = RoomWithOnePart();
  const auto cands = CandidatesBesideACleanedStrip(s);
  ASSERT_FALSE(cands.empty());
  for (const auto& c : cands) {
    // Swept counts every free cell under the port once, cleaned or not: never less than the gain.
    EXPECT_GE(c.swept_m2, c.gain_m2 - 1e-12) << c;
    EXPECT_GT(c.swept_m2, 0.0) << c;
  }
  const TransitCostMap costs(*s.checker, {1.5, 2.25}, 0.04);
  const auto all = RankCandidates(cands, costs, AreaVsTransitObjective());
  AreaVsTransitOptions strict;
  strict.min_new_share = 0.6;
  const auto kept = RankCandidates(cands, costs, AreaVsTransitObjective(strict));
  size_t expected = 0;
  for (const auto& r : all) expected += r.candidate.gain_m2 >= 0.6 * r.candidate.swept_m2;
  EXPECT_EQ(kept.size(), expected);
  EXPECT_LT(kept.size(), all.size());  // the candidate over the cleaned strip is among those dropped
  for (const auto& r : kept) EXPECT_GE(r.candidate.gain_m2, 0.6 * r.candidate.swept_m2) << r.candidate;
}

TEST(PartRanking, TheRepeatWeightChargesTheFloorAPartWouldSweepAgain) {
  // The candidates along the cleaned strip sweep some of it again.
  Scene s = RoomWithOnePart();
  const auto cands = CandidatesBesideACleanedStrip(s);
  const TransitCostMap costs(*s.checker, {1.5, 2.25}, 0.04);
  AreaVsTransitOptions weighed;
  weighed.repeat_weight = 0.5;
  const auto ranked = RankCandidates(cands, costs, AreaVsTransitObjective(weighed));
  ASSERT_FALSE(ranked.empty());
  int charged = 0;
  for (const auto& r : ranked) {
    const double again = r.candidate.swept_m2 - r.candidate.gain_m2;
    EXPECT_NEAR(r.score, r.candidate.gain_m2 - 0.5 * again - 0.3 * r.transit_estimate, 1e-9) << r.candidate;
    charged += again > 0.05;
  }
  EXPECT_GT(charged, 0);  // some candidates do sweep the strip again
  for (size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].score, ranked[i].score);
}

TEST(PartRanking, NearerOfEqualCandidatesWinsAndSmallGainsAreDropped) {
  const Scene s = RoomWithOnePart();
  const auto cands = PartCandidateGenerator(NoWallCandidates()).Generate(s.view);
  // The robot stands at the end of the part's last lane (x = 1.5, y = 2.25).
  const TransitCostMap costs(*s.checker, {1.5, 2.25}, 0.04);
  const auto ranked = RankCandidates(cands, costs, AreaVsTransitObjective());
  ASSERT_FALSE(ranked.empty());
  size_t worthwhile = 0;
  for (const auto& c : cands) worthwhile += c.gain_m2 >= 0.3;  // all reachable in this open room
  EXPECT_EQ(ranked.size(), worthwhile);
  for (const auto& r : ranked) EXPECT_GE(r.candidate.gain_m2, 0.3) << r.candidate;
  for (size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].score, ranked[i].score);
  for (const auto& r : ranked) {
    EXPECT_NEAR(r.score, r.candidate.gain_m2 - 0.3 * r.transit_estimate, 1e-9);
    EXPECT_GE(r.transit_estimate, (r.candidate.start.position() - Eigen::Vector2d(1.5, 2.25)).norm() - 1e-6);
  }
  AreaVsTransitOptions strict;
  strict.min_gain = 1e6;
  EXPECT_TRUE(RankCandidates(cands, costs, AreaVsTransitObjective(strict)).empty());
  // Between the two directions of the beyond-last-lane stretch, the one starting near the robot
  // (x = 1.35) ranks first.
  const RankedCandidate* first = nullptr;
  for (const auto& r : ranked)
    if (r.candidate.border == BorderKind::kBeyondLastLane) {
      first = &r;
      break;
    }
  ASSERT_NE(first, nullptr);
  EXPECT_NEAR(first->candidate.start.x, 1.35, 1e-9);
}

}  // namespace
}  // namespace meander::planner
