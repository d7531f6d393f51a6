#include "meander/planner/boustrophedon_cells.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::planner {
namespace {

// A w x h metre grid of 0.02 m cells, all free but the given rectangles (x0, y0, x1, y1).
struct Mask {
  occupancy::GridGeometry g;
  std::vector<uint8_t> free;
};
Mask Room(double w, double h, const std::vector<std::array<double, 4>>& blocked = {}) {
  Mask m;
  m.g.resolution = 0.02;
  m.g.width = int(std::lround(w / 0.02));
  m.g.height = int(std::lround(h / 0.02));
  m.free.assign(m.g.size(), 1);
  for (size_t i = 0; i < m.g.size(); ++i) {
    const Eigen::Vector2d p = m.g.CellCenter(i);
    for (const auto& b : blocked)
      if (p.x() > b[0] && p.x() < b[2] && p.y() > b[1] && p.y() < b[3]) m.free[i] = 0;
  }
  return m;
}

TEST(Boustrophedon, AnEmptyRoomIsOneCellOfParallelLanesALaneDistanceApartThatSpanIt) {
  // Free centres 2.4 m across (y 0.01 .. 2.39): lines at 0.01, 0.31, ... 2.11, and a strip of
  // 0.28 m to the last free line, which gets a lane of its own at 2.39.
  const Mask m = Room(3.0, 2.4);
  const std::vector<BoustrophedonCell> cells = DecomposeBoustrophedon(m.g, m.free, 0.0);
  ASSERT_EQ(cells.size(), 1u);
  const std::vector<SweepLane>& lanes = cells[0].lanes;
  ASSERT_EQ(lanes.size(), 9u);
  for (size_t k = 0; k < lanes.size(); ++k) {
    EXPECT_NEAR(lanes[k].a.x(), 0.01, 1e-9);
    EXPECT_NEAR(lanes[k].b.x(), 2.99, 1e-9);
    EXPECT_NEAR(lanes[k].a.y(), lanes[k].b.y(), 1e-9);
    if (k + 1 < 8) {
      EXPECT_NEAR(lanes[k + 1].a.y() - lanes[k].a.y(), 0.3, 1e-9);
    }
  }
  EXPECT_NEAR(lanes.back().a.y(), 2.39, 1e-9);
}

TEST(Boustrophedon, ANarrowStripBesideTheLastLaneGetsNoExtraLane) {
  // Free centres 2.16 m across: lines 0.01 .. 2.11, 0.06 m left to 2.17, under the 0.1 m strip.
  const Mask m = Room(3.0, 2.18);
  BoustrophedonOptions o;
  o.edge_strip = 0.1;
  const std::vector<BoustrophedonCell> cells = DecomposeBoustrophedon(m.g, m.free, 0.0, o);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].lanes.size(), 8u);
  o.edge_strip = 0.05;
  EXPECT_EQ(DecomposeBoustrophedon(m.g, m.free, 0.0, o)[0].lanes.size(), 9u);
}

TEST(Boustrophedon, AnObstacleInTheMiddleSplitsTheRoomIntoFourCells) {
  // The sweep (lines along x, stacked in y) meets the table's lower edge: one cell below, one
  // on either side of it, one above, each joined to the ones it touches.
  const Mask m = Room(4.0, 3.0, {{{1.5, 1.2, 2.5, 1.8}}});
  const std::vector<BoustrophedonCell> cells = DecomposeBoustrophedon(m.g, m.free, 0.0);
  ASSERT_EQ(cells.size(), 4u);
  int lanes = 0;
  for (const BoustrophedonCell& c : cells) {
    lanes += int(c.lanes.size());
    for (const SweepLane& l : c.lanes) {
      // No lane runs through the table.
      const bool in_band = l.a.y() > 1.2 && l.a.y() < 1.8;
      if (in_band) {
        EXPECT_TRUE(l.b.x() < 1.5 || l.a.x() > 2.5) << l.a.transpose() << " " << l.b.transpose();
      }
    }
  }
  EXPECT_EQ(cells[0].neighbours.size(), 2u);  // below: the two sides
  EXPECT_EQ(cells[3].neighbours.size(), 2u);  // above: the two sides
  EXPECT_GE(lanes, 11);
}

TEST(Boustrophedon, LanesRunAlongTheGivenDirection) {
  const Mask m = Room(3.0, 2.4);
  const std::vector<BoustrophedonCell> cells = DecomposeBoustrophedon(m.g, m.free, kPi / 2);
  ASSERT_EQ(cells.size(), 1u);
  for (const SweepLane& l : cells[0].lanes) {
    EXPECT_NEAR(l.a.x(), l.b.x(), 1e-9);
    EXPECT_NEAR(std::abs(l.b.y() - l.a.y()), 2.38, 1e-9);
  }
  EXPECT_EQ(cells[0].lanes.size(), 11u);  // 2.98 m across: 0.01 .. 2.71 and 2.99
}

}  // namespace
}  // namespace meander::planner
