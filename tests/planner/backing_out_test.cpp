#include "meander/planner/backing_out.hpp"

#include <gtest/gtest.h>

#include "meander/planner/footprint_checker.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;
using testing::SetRect;

constexpr double kRadius = 0.165;
constexpr double kMargin = 0.02;

// Two rooms side by side, [0, 3] x [0, 3] and [3.2, 6] x [0, 3], the wall between them closed.
occupancy::OccupancyGrid2D TwoClosedRooms() {
  occupancy::OccupancyGrid2D g = MakeBelief(-0.5, -0.5, 6.5, 3.5, 0.05, CellState::kUnknown);
  AddRoom(g, {0.0, 0.0}, {3.0, 3.0});
  AddRoom(g, {3.2, 0.0}, {6.0, 3.0});
  return g;
}

TEST(BackingOut, NothingWorthwhileLeftNeverHelps) {
  const occupancy::OccupancyGrid2D g = TwoClosedRooms();
  const FootprintChecker checker(g, kRadius);
  const TransitCostMap costs(checker, {1.0, 1.0}, kMargin);
  EXPECT_FALSE(BackingOutCanHelp({}, costs, {0.5, 0.5}));
}

// The family apartment's 104 m of backups (perfect localisation, seed 3): every worthwhile start
// lay where the belief gave no way to it, while the dock was reachable.
TEST(BackingOut, StartsCutOffFromTheRobotAndTheDockStayCutOff) {
  const occupancy::OccupancyGrid2D g = TwoClosedRooms();
  const FootprintChecker checker(g, kRadius);
  const TransitCostMap costs(checker, {1.0, 1.0}, kMargin);
  EXPECT_FALSE(BackingOutCanHelp({{4.5, 1.5}, {5.0, 2.5}}, costs, {0.5, 0.5}));
}

// A start the cost map reaches failed in OMPL or by a bump: from elsewhere it may work.
TEST(BackingOut, AReachableStartThatFailedMayWorkFromElsewhere) {
  const occupancy::OccupancyGrid2D g = TwoClosedRooms();
  const FootprintChecker checker(g, kRadius);
  const TransitCostMap costs(checker, {1.0, 1.0}, kMargin);
  EXPECT_TRUE(BackingOutCanHelp({{4.5, 1.5}, {2.5, 2.5}}, costs, {0.5, 0.5}));
}

// The robot in a pocket of its own belief (cells it took for occupied close it in): the dock is
// unreachable, and the way back along the trail leads out.
TEST(BackingOut, WalledInByItsOwnBeliefTheWayBackLeadsOut) {
  occupancy::OccupancyGrid2D g = TwoClosedRooms();
  SetRect(g, {1.9, 1.9}, {2.0, 3.0}, CellState::kOccupied);
  SetRect(g, {1.9, 1.9}, {3.0, 2.0}, CellState::kOccupied);
  const FootprintChecker checker(g, kRadius);
  const TransitCostMap costs(checker, {2.5, 2.5}, kMargin);
  EXPECT_TRUE(BackingOutCanHelp({{4.5, 1.5}}, costs, {0.5, 0.5}));
  // The same starts seen from the open part of the room: cut off.
  const TransitCostMap open_costs(checker, {1.0, 1.0}, kMargin);
  EXPECT_FALSE(BackingOutCanHelp({{4.5, 1.5}}, open_costs, {0.5, 0.5}));
}

}  // namespace
}  // namespace meander::planner
