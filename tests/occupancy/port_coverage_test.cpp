#include "meander/occupancy/port_coverage.hpp"

#include <gtest/gtest.h>

#include "meander/core/angles.hpp"

namespace meander::occupancy {
namespace {

GridGeometry Grid() {
  GridGeometry g;
  g.width = 150;
  g.height = 100;
  g.resolution = 0.02;
  return g;  // [0, 3] x [0, 2]
}

// Drives from (x0, y) to (x1, y) in steps of 0.01 m (0.1 m/s at 0.1 s cycles).
void Drive(PortCoverage& cov, double x0, double x1, double y) {
  const double th = x1 > x0 ? 0.0 : kPi;
  const int n = int(std::round(std::abs(x1 - x0) / 0.01));
  for (int i = 0; i <= n; ++i) cov.AddPose({x0 + (x1 - x0) * i / n, y, th});
}

TEST(PortCoverage, StraightDriveCleansAStripOfPortWidth) {
  PortCoverage cov(Grid(), 0.3);
  Drive(cov, 0.5, 2.5, 1.005);
  // Cells with centres within 0.15 m of y = 1.005 and x in [0.5, 2.5].
  EXPECT_EQ(cov.PassesAt({1.5, 1.005}), 1);
  EXPECT_EQ(cov.PassesAt({1.5, 1.15}), 1);
  EXPECT_EQ(cov.PassesAt({1.5, 0.87}), 1);
  EXPECT_EQ(cov.PassesAt({1.5, 1.17}), 0);
  EXPECT_EQ(cov.PassesAt({1.5, 0.83}), 0);
  EXPECT_EQ(cov.PassesAt({0.45, 1.0}), 0);
  EXPECT_EQ(cov.PassesAt({2.55, 1.0}), 0);
  // 2.0 m x 0.3 m = 0.6 m^2 = 1500 cells of 0.02 m: 100 columns x 15 rows.
  EXPECT_EQ(cov.CleanedCells(), 100u * 15u);
  EXPECT_NEAR(cov.CleanedArea(), 0.6, 1e-9);
  EXPECT_DOUBLE_EQ(cov.RepeatedShare(), 0.0);
}

TEST(PortCoverage, BackAndForthCountsTwoPasses) {
  PortCoverage cov(Grid(), 0.3);
  Drive(cov, 0.5, 2.5, 1.005);
  // Turn on the spot at the end (one pose change of pi in small steps).
  for (int i = 1; i <= 30; ++i) cov.AddPose({2.5, 1.005, kPi * i / 30});
  Drive(cov, 2.5, 0.5, 1.005);
  EXPECT_EQ(cov.PassesAt({1.5, 1.005}), 2);
  EXPECT_EQ(cov.PassesAt({1.0, 0.9}), 2);
  // Every strip cell twice; the half of the turn's disk beyond the lane end (pi 0.15^2 / 2) once.
  EXPECT_EQ(cov.RepeatedCells(), 1500u);
  const double half_disk_cells = kPi * 0.15 * 0.15 / 2 / (0.02 * 0.02);
  EXPECT_NEAR(cov.RepeatedShare(), 1500.0 / (1500.0 + half_disk_cells), 0.01);
}

TEST(PortCoverage, AdjoiningLanesDoNotOverlap) {
  PortCoverage cov(Grid(), 0.3);
  Drive(cov, 0.5, 2.5, 0.705);
  cov.Break();  // lane switch not simulated: a jump
  Drive(cov, 2.5, 0.5, 1.005);
  EXPECT_EQ(cov.CleanedCells(), 2u * 100u * 15u);
  EXPECT_EQ(cov.RepeatedCells(), 0u);
}

TEST(PortCoverage, TurnOnTheSpotSweepsADisk) {
  PortCoverage cov(Grid(), 0.3);
  for (int i = 0; i <= 64; ++i) cov.AddPose({1.5, 1.0, kTwoPi * i / 64});
  EXPECT_GE(cov.PassesAt({1.5 + 0.1, 1.0 + 0.05}), 1);
  EXPECT_GE(cov.PassesAt({1.5 - 0.07, 1.0 - 0.1}), 1);
  EXPECT_EQ(cov.PassesAt({1.5 + 0.14, 1.0 + 0.14}), 0);
  EXPECT_NEAR(cov.CleanedArea(), kPi * 0.15 * 0.15, 0.01);
}

}  // namespace
}  // namespace meander::occupancy
