#include "meander/planner/repeat_share_field.hpp"

#include <gtest/gtest.h>

namespace meander::planner {
namespace {

occupancy::GridGeometry Grid(double x0, double y0, double w, double h, double res) {
  occupancy::GridGeometry g;
  g.resolution = res;
  g.origin_x = x0;
  g.origin_y = y0;
  g.width = int(std::lround(w / res));
  g.height = int(std::lround(h / res));
  return g;
}

void DriveLane(occupancy::PortCoverage& cleaned, double x0, double x1, double y) {
  for (double x = x0; x <= x1 + 1e-9; x += 0.02) cleaned.AddPose({x, y, 0.0});
  cleaned.Break();
}

double ShareAt(const std::vector<float>& share, const occupancy::GridGeometry& g, double x, double y) {
  int c = 0, r = 0;
  g.CellOf(x, y, &c, &r);
  return share[g.Index(c, r)];
}

TEST(OncePassedShare, FloorCleanedOnceCostsAndFloorRepeatedOrUncleanedDoesNot) {
  const auto g = Grid(0.0, 0.0, 4.0, 3.0, 0.05);
  occupancy::PortCoverage cleaned(g, 0.3);
  DriveLane(cleaned, 0.5, 3.5, 1.0);  // once
  DriveLane(cleaned, 0.5, 3.5, 2.0);  // twice
  DriveLane(cleaned, 0.5, 3.5, 2.0);
  const auto share = OncePassedShare(g, cleaned, 0.3);
  ASSERT_EQ(share.size(), g.size());
  EXPECT_GT(ShareAt(share, g, 2.0, 1.0), 0.8);   // on the lane cleaned once
  EXPECT_LT(ShareAt(share, g, 2.0, 2.0), 0.01);  // on the lane cleaned twice: repeated already
  EXPECT_LT(ShareAt(share, g, 2.0, 0.3), 0.01);  // uncleaned floor
  // Beside the once-cleaned lane the window reaches part of it: between the two.
  const double beside = ShareAt(share, g, 2.0, 1.2);
  EXPECT_GT(beside, 0.1);
  EXPECT_LT(beside, 0.9);
  for (float v : share) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
}

TEST(OncePassedShare, WithUncleanedFloorTooOnlyRepeatedFloorIsFree) {
  const auto g = Grid(0.0, 0.0, 4.0, 3.0, 0.05);
  occupancy::PortCoverage cleaned(g, 0.3);
  DriveLane(cleaned, 0.5, 3.5, 1.0);
  DriveLane(cleaned, 0.5, 3.5, 2.0);
  DriveLane(cleaned, 0.5, 3.5, 2.0);
  const auto share = OncePassedShare(g, cleaned, 0.3, true);
  EXPECT_GT(ShareAt(share, g, 2.0, 1.0), 0.8);
  EXPECT_GT(ShareAt(share, g, 2.0, 0.3), 0.99);
  // The window (7 cells) is a row wider than the 0.3 m strip the lanes swept (6 cells).
  EXPECT_LT(ShareAt(share, g, 2.0, 2.0), 0.15);
}

TEST(OncePassedShare, ACleanedMapOnAnotherGridIsLookedUpByPosition) {
  const auto planning = Grid(1.0, 0.5, 3.0, 2.0, 0.05);
  const auto belief = Grid(-2.0, -2.0, 8.0, 8.0, 0.05);
  occupancy::PortCoverage cleaned(belief, 0.3);
  DriveLane(cleaned, 0.0, 5.0, 1.5);
  const auto share = OncePassedShare(planning, cleaned, 0.3);
  EXPECT_GT(ShareAt(share, planning, 2.5, 1.5), 0.8);
  EXPECT_LT(ShareAt(share, planning, 2.5, 2.2), 0.01);
}

}  // namespace
}  // namespace meander::planner
