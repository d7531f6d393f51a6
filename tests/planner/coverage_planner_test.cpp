#include "meander/planner/coverage_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "meander/core/angles.hpp"
#include "meander/occupancy/distance_transform.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;
using testing::SetRect;

// Drives every cell of the tour as a planned part drives it (its lanes, turns on the spot and
// straight switches between them) into a port coverage.
occupancy::PortCoverage DriveCells(const CoveragePlan& plan, double port) {
  occupancy::PortCoverage cov(plan.geometry, port);
  double last_heading = 0.0;
  bool turning = false;  // a lane or switch before this stretch: turn on the spot first
  auto stretch = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    if (turning) {
      const double turn = AngleDiff(heading, last_heading);
      for (int k = 0; k <= 20; ++k) cov.AddPose(Pose2(a.x(), a.y(), last_heading + turn * k / 20.0));
    }
    const int n = std::max(1, int(std::ceil((b - a).norm() / 0.01)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (double(i) / n);
      cov.AddPose(Pose2(p.x(), p.y(), heading));
    }
    last_heading = heading;
    turning = true;
  };
  for (const PlannedStep& st : plan.tour) {
    const auto lanes = StepLanes(plan, st);
    cov.Break();
    turning = false;
    for (size_t i = 0; i < lanes.size(); ++i) {
      stretch(lanes[i].first, lanes[i].second);
      if (i + 1 < lanes.size()) stretch(lanes[i].second, lanes[i + 1].first);
    }
  }
  return cov;
}

CoveragePlanInput Input(const occupancy::OccupancyGrid2D& belief, const occupancy::PortCoverage& cleaned,
                        const Eigen::Vector2d& start) {
  CoveragePlanInput in;
  in.belief = &belief;
  in.cleaned = &cleaned;
  in.start = start;
  in.end = start;
  in.clearance = 0.2;
  in.edge_strip = 0.05;
  in.min_lane_length = 0.1;
  return in;
}

// The floor the port can reach: free cells within half a port of a centre the body may take.
double ReachedShare(const occupancy::OccupancyGrid2D& belief, const occupancy::PortCoverage& cov, double clearance,
                    double port) {
  const occupancy::GridGeometry& g = belief.geometry;
  std::vector<uint8_t> blocked(g.size(), 0), centre(g.size(), 0);
  for (size_t i = 0; i < g.size(); ++i) blocked[i] = belief.cells[i] != CellState::kFree;
  const std::vector<float> to_blocked = occupancy::DistanceToMask(g, blocked);
  for (size_t i = 0; i < g.size(); ++i) centre[i] = to_blocked[i] >= clearance;
  const std::vector<float> to_centre = occupancy::DistanceToMask(g, centre);
  size_t reach = 0, swept = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    if (belief.cells[i] != CellState::kFree || to_centre[i] > 0.5 * port - 0.5 * g.resolution) continue;
    ++reach;
    swept += cov.passes()[i] > 0;
  }
  return reach ? double(swept) / double(reach) : 0.0;
}

// An empty 4 x 3 m room: the cells' lanes sweep (nearly) all the floor the port can reach, and
// the tour takes every cell once.
TEST(CoveragePlanner, TheCellsOfAnEmptyRoomCoverItsReachableFloor) {
  occupancy::OccupancyGrid2D belief = MakeBelief(-0.5, -0.5, 4.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(belief, {0, 0}, {4, 3});
  occupancy::PortCoverage cleaned(belief.geometry, 0.3);
  const CoveragePlan plan = PlanCoverage(Input(belief, cleaned, {0.5, 0.5}));
  ASSERT_FALSE(plan.empty());
  EXPECT_EQ(plan.rooms.size(), 1u);
  std::set<size_t> seen;
  for (const PlannedStep& st : plan.tour) EXPECT_TRUE(seen.insert(st.cell).second) << "cell " << st.cell << " twice";
  size_t with_lanes = 0;
  for (const PlannedCell& c : plan.cells) with_lanes += !c.cell.lanes.empty();
  EXPECT_EQ(seen.size(), with_lanes);
  EXPECT_EQ(plan.unreachable_cells, 0);
  const occupancy::PortCoverage cov = DriveCells(plan, 0.3);
  EXPECT_GE(ReachedShare(belief, cov, 0.2, 0.3), 0.99);
  // Along the room's long walls: no more lanes than 3 m / 0.3 m and a strip lane.
  size_t lanes = 0;
  for (const PlannedCell& c : plan.cells) lanes += c.cell.lanes.size();
  EXPECT_LE(lanes, 11u);
}

// A room whose walls the robot went along (map nodes every 0.1 m, a lane distance from the
// walls, as the edge pass leaves them), the band along the walls cleaned: every cell's first
// lane lies beside those nodes, and the tour is marked so.
TEST(CoveragePlanner, EveryFirstLaneAdjoinsMappedNodes) {
  occupancy::OccupancyGrid2D belief = MakeBelief(-0.5, -0.5, 5.5, 4.5, 0.05, CellState::kUnknown);
  AddRoom(belief, {0, 0}, {5, 4});
  SetRect(belief, {2.0, 1.5}, {2.8, 2.3}, CellState::kOccupied);  // a cupboard in the middle
  occupancy::PortCoverage cleaned(belief.geometry, 0.3);
  CoveragePlanInput in = Input(belief, cleaned, {0.3, 0.3});
  const double d = 0.2;  // the trail's distance from the walls
  for (double t = d; t <= 5.0 - d; t += 0.1) {
    for (double y : {d, 4.0 - d}) {
      in.nodes.push_back({t, y});
      cleaned.AddPose(Pose2(t, y, 0.0));
    }
  }
  cleaned.Break();
  for (double t = d; t <= 4.0 - d; t += 0.1) {
    for (double x : {d, 5.0 - d}) {
      in.nodes.push_back({x, t});
    }
  }
  for (double x : {d, 5.0 - d}) {
    for (double t = d; t <= 4.0 - d; t += 0.01) cleaned.AddPose(Pose2(x, t, kPi / 2));
    cleaned.Break();
  }
  // Round the cupboard too.
  for (double t = 1.8; t <= 3.0; t += 0.1) {
    for (double y : {1.3, 2.5}) in.nodes.push_back({t, y});
    for (double x : {1.8, 3.0}) in.nodes.push_back({x, t - 0.3});
  }
  const CoveragePlan plan = PlanCoverage(in);
  ASSERT_FALSE(plan.empty());
  for (const PlannedStep& st : plan.tour) EXPECT_TRUE(st.adjoins_map) << "cell " << st.cell;
}

// A 6 m x 1.2 m hall: its lanes run along it, not across.
TEST(CoveragePlanner, AHallIsSweptAlongItsLength) {
  occupancy::OccupancyGrid2D belief = MakeBelief(-0.5, -0.5, 6.5, 1.7, 0.05, CellState::kUnknown);
  AddRoom(belief, {0, 0}, {6, 1.2});
  occupancy::PortCoverage cleaned(belief.geometry, 0.3);
  const CoveragePlan plan = PlanCoverage(Input(belief, cleaned, {0.3, 0.6}));
  ASSERT_EQ(plan.rooms.size(), 1u);
  EXPECT_NEAR(std::abs(std::cos(plan.rooms[0].direction)), 1.0, 1e-6);
  size_t lanes = 0;
  for (const PlannedCell& c : plan.cells) lanes += c.cell.lanes.size();
  EXPECT_LE(lanes, 4u);
}

// Two rooms joined by a 0.8 m door, the second drawn at 25 degrees to the grid: each room's
// lanes run along its own walls.
TEST(CoveragePlanner, TwoRoomsThroughADoorAreSweptAlongTheirOwnWalls) {
  occupancy::OccupancyGrid2D belief = MakeBelief(-0.5, -4.0, 9.5, 5.0, 0.05, CellState::kUnknown);
  const occupancy::GridGeometry& g = belief.geometry;
  AddRoom(belief, {0, 0}, {3.5, 3});
  // The turned room: a 3.5 x 3 m rectangle turned by 25 degrees about (5.5, 0.2).
  const double turn = DegToRad(25.0);
  const Eigen::Vector2d o(5.0, -0.5), u(std::cos(turn), std::sin(turn)), v(-std::sin(turn), std::cos(turn));
  auto in_turned = [&](const Eigen::Vector2d& p, double grow) {
    const Eigen::Vector2d q = p - o;
    return q.dot(u) >= -grow && q.dot(u) <= 3.5 + grow && q.dot(v) >= -grow && q.dot(v) <= 3.0 + grow;
  };
  for (size_t i = 0; i < g.size(); ++i) {
    const Eigen::Vector2d p = g.CellCenter(i);
    if (in_turned(p, 0.1) && belief.cells[i] != CellState::kFree) belief.cells[i] = CellState::kOccupied;
  }
  for (size_t i = 0; i < g.size(); ++i)
    if (in_turned(g.CellCenter(i), 0.0)) belief.cells[i] = CellState::kFree;
  // A corridor 0.8 m wide from the first room's right wall to the turned room's left wall.
  SetRect(belief, {3.4, 0.9}, {5.6, 1.7}, CellState::kFree);
  SetRect(belief, {3.5, 0.8}, {4.95, 0.85}, CellState::kOccupied);
  SetRect(belief, {3.5, 1.75}, {4.7, 1.8}, CellState::kOccupied);
  occupancy::PortCoverage cleaned(belief.geometry, 0.3);
  const CoveragePlan plan = PlanCoverage(Input(belief, cleaned, {0.5, 0.5}));
  ASSERT_GE(plan.rooms.size(), 2u);
  auto room_at = [&](const Eigen::Vector2d& p) {
    int c = 0, r = 0;
    g.CellOf(p.x(), p.y(), &c, &r);
    return plan.room_label[g.Index(c, r)];
  };
  const int first = room_at({1.0, 1.5}), turned = room_at(o + 1.75 * u + 1.5 * v);
  ASSERT_GE(first, 0);
  ASSERT_GE(turned, 0);
  ASSERT_NE(first, turned);
  auto quarter = [](double a) {
    a = std::fmod(a, 0.5 * kPi);
    return a < 0 ? a + 0.5 * kPi : a;
  };
  EXPECT_NEAR(quarter(plan.rooms[size_t(first)].direction), 0.0, 0.02);
  EXPECT_NEAR(quarter(plan.rooms[size_t(turned)].direction), turn, 0.02);
  // The cells of the turned room have lanes at its angle (modulo a half turn).
  for (const PlannedCell& c : plan.cells) {
    if (c.room != turned) continue;
    for (const SweepLane& l : c.cell.lanes) {
      if ((l.b - l.a).norm() < 0.5) continue;
      const double a = std::atan2(l.b.y() - l.a.y(), l.b.x() - l.a.x());
      EXPECT_NEAR(quarter(a), turn, 0.02);
    }
  }
}

}  // namespace
}  // namespace meander::planner
