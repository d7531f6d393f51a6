#include "meander/planner/uncleaned_slivers.hpp"

#include <gtest/gtest.h>

#include "meander/core/angles.hpp"
#include "testing/belief_maps.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using testing::AddRoom;
using testing::MakeBelief;

// A 3 m x 2 m room. The port cleaned two lanes along x at y = 0.5 and y = 0.85 (0.35 m apart: a
// 5 cm line between them stays uncleaned, as between two lanes whose estimates were off), and
// nothing north of y = 1.0 (a band of floor really left, 1 m wide).
struct Room {
  occupancy::OccupancyGrid2D grid = MakeBelief(-0.5, -0.5, 3.5, 2.5, 0.05, CellState::kUnknown);
  occupancy::PortCoverage cleaned{grid.geometry, 0.3};
  Room() {
    AddRoom(grid, {0.0, 0.0}, {3.0, 2.0});
    // East along y = 0.5, a switch north at x = 2.8 (port along x: it sweeps x 2.65 ... 2.95
    // only), west along y = 0.85.
    for (double x = 0.2; x <= 2.8 + 1e-9; x += 0.05) cleaned.AddPose({x, 0.5, 0.0});
    for (double y = 0.5; y <= 0.85 + 1e-9; y += 0.05) cleaned.AddPose({2.8, y, kPi / 2});
    for (double x = 2.8; x >= 0.2 - 1e-9; x -= 0.05) cleaned.AddPose({x, 0.85, kPi});
  }
  bool Uncleaned(const Eigen::Vector2d& p) const { return cleaned.PassesAt(p) == 0; }
  size_t At(double x, double y) const {
    int c = 0, r = 0;
    grid.geometry.CellOf(x, y, &c, &r);
    return grid.geometry.Index(c, r);
  }
};

TEST(UncleanedSlivers, TheLineBetweenTwoLanesIsASliverTheFloorLeftIsNot) {
  const Room room;
  ASSERT_TRUE(room.Uncleaned({1.5, 0.675})) << "the test's lanes leave no line between them";
  const std::vector<uint8_t> s = UncleanedSlivers(room.grid, room.cleaned, 0.15);
  ASSERT_EQ(s.size(), room.grid.geometry.size());
  // The line between the lanes, away from the lane ends.
  for (double x = 0.5; x <= 2.5; x += 0.1) EXPECT_TRUE(s[room.At(x, 0.675)]) << "x " << x;
  // The band north of the lanes, at least min_width wide, stays gain: its cells and its edge.
  for (double x = 0.5; x <= 2.5; x += 0.1)
    for (const double y : {1.05, 1.4, 1.9}) EXPECT_FALSE(s[room.At(x, y)]) << x << ", " << y;
  // Cleaned floor and walls are no slivers.
  EXPECT_FALSE(s[room.At(1.5, 0.5)]);
  EXPECT_FALSE(s[room.At(1.5, -0.1)]);
}

TEST(UncleanedSlivers, AWidthOfOneCellOrLessFindsNone) {
  const Room room;
  for (const double w : {0.0, 0.05})
    for (uint8_t v : UncleanedSlivers(room.grid, room.cleaned, w)) EXPECT_EQ(v, 0);
}

TEST(UncleanedSlivers, AStripWiderThanTheWidthStays) {
  const Room room;
  // The 0.05 m line is a sliver at 0.1 m, and the 0.85 m band is no sliver even at 0.6 m.
  EXPECT_TRUE(UncleanedSlivers(room.grid, room.cleaned, 0.1)[room.At(1.5, 0.675)]);
  const std::vector<uint8_t> wide = UncleanedSlivers(room.grid, room.cleaned, 0.6);
  EXPECT_FALSE(wide[room.At(1.5, 1.4)]);
  EXPECT_TRUE(wide[room.At(1.5, 0.675)]);
}

}  // namespace
}  // namespace meander::planner
