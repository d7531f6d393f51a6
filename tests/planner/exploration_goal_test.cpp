#include "meander/planner/exploration_goal.hpp"

#include <gtest/gtest.h>

#include "meander/planner/footprint_checker.hpp"
#include "meander/planner/transit_cost_map.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;
using testing::SetRect;

constexpr double kRadius = 0.165;
constexpr double kMargin = 0.04;

// A 4 m x 3 m room seen whole, its walls as the beams leave them: occupied where beams ended,
// a one-cell unknown gap every 0.3 m, unknown beyond. (Cell centres lie at 0.025 + 0.05 k.)
occupancy::OccupancyGrid2D RoomWithGappyWalls() {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  for (double s = 0.125; s < 4.0; s += 0.3) {
    SetRect(g, {s - 0.01, -0.1}, {s + 0.01, 0.0}, CellState::kUnknown);
    SetRect(g, {s - 0.01, 3.0}, {s + 0.01, 3.1}, CellState::kUnknown);
  }
  for (double s = 0.125; s < 3.0; s += 0.3) {
    SetRect(g, {-0.1, s - 0.01}, {0.0, s + 0.01}, CellState::kUnknown);
    SetRect(g, {4.0, s - 0.01}, {4.1, s + 0.01}, CellState::kUnknown);
  }
  return g;
}

std::optional<Eigen::Vector2d> Goal(const occupancy::OccupancyGrid2D& g, const Eigen::Vector2d& from, double opening,
                                    const std::vector<Eigen::Vector2d>& earlier = {}, double min_unknown = 0.0) {
  const FootprintChecker checker(g, kRadius);
  const TransitCostMap costs(checker, from, kMargin);
  ExplorationGoalOptions o;
  o.min_opening = opening;
  o.min_unknown_width = min_unknown;
  return ChooseExplorationGoal(
      g, from, earlier, [&](const Eigen::Vector2d& p) { return checker.IsValid(p, kMargin); },
      [&](const Eigen::Vector2d& p) { return costs.CostTo(p); }, o);
}

// The empty 6.5 m x 11 m room (HouseExpo 75555…, perfect localisation): 88 m of exploration
// drives from gap to gap along walls the beams had all seen.
TEST(ExplorationGoal, GapsInASeenWallOpenUpNothing) {
  const occupancy::OccupancyGrid2D g = RoomWithGappyWalls();
  EXPECT_FALSE(Goal(g, {2.0, 1.5}, 0.33).has_value());
  // The rule before: every gap is a goal.
  EXPECT_TRUE(Goal(g, {2.0, 1.5}, 0.0).has_value());
}

// A bed the beams saw from one side only: its seen edge has gaps, its inside is unknown.
TEST(ExplorationGoal, TheUnseenInsideOfFurnitureOpensUpNothing) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  SetRect(g, {1.5, 1.5}, {3.1, 3.0}, CellState::kUnknown);
  SetRect(g, {1.45, 1.45}, {3.15, 1.5}, CellState::kOccupied);
  SetRect(g, {1.45, 1.45}, {1.5, 3.0}, CellState::kOccupied);
  SetRect(g, {3.1, 1.45}, {3.15, 3.0}, CellState::kOccupied);
  for (double s = 1.625; s < 3.1; s += 0.25) SetRect(g, {s - 0.01, 1.45}, {s + 0.01, 1.5}, CellState::kUnknown);
  EXPECT_FALSE(Goal(g, {0.5, 0.5}, 0.33).has_value());
  EXPECT_TRUE(Goal(g, {0.5, 0.5}, 0.0).has_value());
}

// A beam that ended a hair behind a wall marks the wall's cell free: a one-cell passage seen
// free through the wall, the unknown outside beyond it (HouseExpo 3a97…, perfect localisation:
// 57 m of drives to such cells after the rooms were cleaned).
TEST(ExplorationGoal, AGapSeenFreeThroughAWallOpensUpNothing) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  SetRect(g, {-0.1, 1.46}, {0.0, 1.49}, CellState::kFree);  // on a row of the goal lattice
  EXPECT_FALSE(Goal(g, {1.0, 1.5}, 0.33).has_value());
  EXPECT_TRUE(Goal(g, {1.0, 1.5}, 0.0).has_value());
}

// A wall at 45 degrees as the beams draw it: a chain of cells that touch only at their corners,
// the unknown outside beyond. A ray along the diagonal steps from a free cell to an unknown one
// between two occupied ones; the opening test there sees both.
TEST(ExplorationGoal, ADiagonalWallDrawnCornerToCornerOpensUpNothing) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.0, 4.0, 0.05, CellState::kUnknown);
  const occupancy::GridGeometry& geo = g.geometry;
  int c0 = 0, r0 = 0;
  geo.CellOf(0.025, 0.025, &c0, &r0);
  for (int r = 0; r < geo.height; ++r)
    for (int c = 0; c < geo.width; ++c) {
      const int i = c - c0, j = r - r0;
      CellState& cell = g.cells[geo.Index(c, r)];
      if (i >= 0 && j >= 0 && i + j <= 58) cell = CellState::kFree;
      else if (i + j == 59 && i >= -2 && j >= -2) cell = CellState::kOccupied;
      else if ((i < 0 && i >= -2 && j >= -2 && j <= 61) || (j < 0 && j >= -2 && i >= -2 && i <= 61)) cell = CellState::kOccupied;
    }
  EXPECT_FALSE(Goal(g, {0.8, 0.8}, 0.33).has_value());
  EXPECT_TRUE(Goal(g, {0.8, 0.8}, 0.0).has_value());
}

// The beams leave a line of unseen cells in front of a wall they met at a grazing angle: no room
// lies behind it. The door of the next test still leads into one.
TEST(ExplorationGoal, AnUnseenLineInFrontOfAWallOpensUpNothing) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 4.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  SetRect(g, {0.0, 2.96}, {4.0, 2.99}, CellState::kUnknown);
  EXPECT_FALSE(Goal(g, {2.0, 1.5}, 0.33, {}, 0.25).has_value());
  EXPECT_TRUE(Goal(g, {2.0, 1.5}, 0.33, {}, 0.0).has_value());
}

// A 0.8 m door into a room no beam has seen: the goal lies in reach of the door.
TEST(ExplorationGoal, ADoorIntoAnUnseenRoomIsAGoal) {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 8.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  SetRect(g, {4.0, 1.1}, {4.1, 1.9}, CellState::kFree);  // the door; the room beyond stays unknown
  for (double min_unknown : {0.0, 0.25}) {
    const auto goal = Goal(g, {1.0, 1.5}, 0.33, {}, min_unknown);
    ASSERT_TRUE(goal.has_value()) << min_unknown;
    EXPECT_LT((*goal - Eigen::Vector2d(4.0, 1.5)).norm(), 0.6) << min_unknown;
  }
}

// Of two doors, the one the robot reaches with less transit; once it was driven to, the other.
TEST(ExplorationGoal, TheNearestOpeningFirstThenTheNext) {
  occupancy::OccupancyGrid2D g = MakeBelief(-1.5, -0.5, 8.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {4.0, 3.0});
  SetRect(g, {4.0, 1.1}, {4.1, 1.9}, CellState::kFree);
  SetRect(g, {-0.1, 1.1}, {0.0, 1.9}, CellState::kFree);
  const auto first = Goal(g, {3.0, 1.5}, 0.33);
  ASSERT_TRUE(first.has_value());
  EXPECT_GT(first->x(), 3.3);
  const auto second = Goal(g, {3.0, 1.5}, 0.33, {*first});
  ASSERT_TRUE(second.has_value());
  EXPECT_LT(second->x(), 0.7);
}

}  // namespace
}  // namespace meander::planner
