#include "meander/world/grid_ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {
namespace {

// Brute-force oracle: the smallest t >= 0 at which the ray enters any blocking cell (slab test
// against every cell's square), or +inf.
double OracleDistance(const FloorPlan& plan, const Eigen::Vector2d& o, double angle) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  for (int row = 0; row < plan.grid.height; ++row)
    for (int col = 0; col < plan.grid.width; ++col) {
      if (plan.cells[plan.grid.Index(col, row)] == CellClass::kFree) continue;
      const double x0 = plan.grid.origin_x + col * plan.grid.resolution, x1 = x0 + plan.grid.resolution;
      const double y0 = plan.grid.origin_y + row * plan.grid.resolution, y1 = y0 + plan.grid.resolution;
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
      auto slab = [&](double oo, double d, double lo, double hi) {
        if (d == 0.0) return oo >= lo && oo < hi;
        double a = (lo - oo) / d, b = (hi - oo) / d;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        return t0 <= t1;
      };
      if (slab(o.x(), dx, x0, x1) && slab(o.y(), dy, y0, y1)) best = std::min(best, t0);
    }
  return best;
}

RayHit CastOccupied(const FloorPlan& plan, const Eigen::Vector2d& o, double angle, double max_range) {
  return CastRay(plan.grid, o, angle, max_range, [&](size_t c) { return plan.cells[c] != CellClass::kFree; });
}

TEST(GridRayCaster, AxisAlignedWallsAreHitAtTheirExactDistance) {
  const FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  const Eigen::Vector2d o(1.0, 1.2);
  EXPECT_NEAR(CastOccupied(room, o, 0.0, 10.0).distance, 3.0, 1e-12);
  EXPECT_NEAR(CastOccupied(room, o, kPi / 2, 10.0).distance, 1.8, 1e-12);
  EXPECT_NEAR(CastOccupied(room, o, -kPi, 10.0).distance, 1.0, 1e-12);
  EXPECT_NEAR(CastOccupied(room, o, -kPi / 2, 10.0).distance, 1.2, 1e-12);
  // Oblique rays meet the same walls at the analytic distance (not a multiple of a step).
  for (double deg : {10.0, 33.3, 71.0, 135.0, 200.0, 300.0}) {
    const double a = DegToRad(deg), c = std::cos(a), s = std::sin(a);
    const double tx = c > 0 ? (4.0 - o.x()) / c : (c < 0 ? -o.x() / c : 1e9);
    const double ty = s > 0 ? (3.0 - o.y()) / s : (s < 0 ? -o.y() / s : 1e9);
    const RayHit hit = CastOccupied(room, o, a, 10.0);
    ASSERT_TRUE(hit.hit) << deg;
    EXPECT_NEAR(hit.distance, std::min(tx, ty), 1e-12) << deg;
  }
}

TEST(GridRayCaster, DiagonalWallMatchesTheStaircaseGeometryAndTheLine) {
  // A wall along y = x (cells whose centre is within a band around the line).
  FloorPlan plan = MakeEmptyPlan({100, 100, 0.02, 0.0, 0.0}, CellClass::kFree);
  SetCellsInPolygon(plan, {{0.0, 0.03}, {0.03, 0.0}, {2.0, 1.97}, {1.97, 2.0}}, CellClass::kOccupied);
  RebuildSpans(plan);
  const Eigen::Vector2d o(1.5, 0.47);
  // Toward the wall at 135 deg: the line y = x is reached at t = (1.5 - 0.47) / sqrt(2).
  const RayHit hit = CastOccupied(plan, o, DegToRad(135.0), 5.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.distance, OracleDistance(plan, o, DegToRad(135.0)), 1e-12);
  EXPECT_NEAR(hit.distance, 1.03 / std::sqrt(2.0), 0.02 * std::sqrt(2.0));  // within a cell of the line
}

TEST(GridRayCaster, AgreesWithBruteForceOnRandomWorlds) {
  Rng rng = Rng::ForPurpose(7, "ray_caster_test");
  for (int world = 0; world < 4; ++world) {
    FloorPlan plan = MakeEmptyPlan({40, 30, 0.05, -0.3, 0.7}, CellClass::kFree);
    for (auto& c : plan.cells)
      if (rng.Uniform() < 0.08) c = CellClass::kOccupied;
    RebuildSpans(plan);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d o(rng.Uniform(-0.3, 1.7), rng.Uniform(0.7, 2.2));
      const double angle = rng.Uniform(-kPi, kPi);
      const double oracle = OracleDistance(plan, o, angle);
      const RayHit hit = CastOccupied(plan, o, angle, 100.0);
      if (std::isinf(oracle)) {
        EXPECT_FALSE(hit.hit) << "world " << world << " ray " << i;
      } else {
        ASSERT_TRUE(hit.hit) << "world " << world << " ray " << i;
        EXPECT_NEAR(hit.distance, oracle, 1e-9) << "world " << world << " ray " << i;
      }
    }
  }
}

TEST(GridRayCaster, RespectsMaxRangeAndClipsOutsideOrigins) {
  const FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.05);
  EXPECT_FALSE(CastOccupied(room, {1.0, 1.5}, 0.0, 2.9).hit);
  EXPECT_TRUE(CastOccupied(room, {1.0, 1.5}, 0.0, 3.01).hit);
  // From outside the grid (origin x = -0.1 - 1): the ray enters at the grid edge, which is the
  // outer face of the left wall.
  const RayHit outside = CastOccupied(room, {-1.1, 1.5}, 0.0, 10.0);
  ASSERT_TRUE(outside.hit);
  EXPECT_NEAR(outside.distance, 1.0, 1e-12);
  EXPECT_FALSE(CastOccupied(room, {-1.1, 1.5}, kPi, 10.0).hit);
  // An origin inside a blocking cell hits at distance 0.
  const RayHit inside = CastOccupied(room, {-0.05, 1.5}, 0.3, 10.0);
  ASSERT_TRUE(inside.hit);
  EXPECT_EQ(inside.distance, 0.0);
}

TEST(GridRayCaster, HeightAwareCastsSeeLegsButPassUnderTableTops) {
  FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  AddTable(room, "table", {2.0, 1.0}, {2.8, 2.0}, 0.72, 0.03, 0.06);
  // At 0.05 m a ray between the legs passes under the top to the far wall.
  EXPECT_NEAR(CastRayAtHeight(room, {1.0, 1.5}, 0.0, 10.0, 0.05).distance, 3.0, 1e-12);
  // At the top's height it stops at the table's near edge.
  EXPECT_NEAR(CastRayAtHeight(room, {1.0, 1.5}, 0.0, 10.0, 0.71).distance, 1.0, 1e-12);
  // A ray through a leg at robot height stops at the leg.
  EXPECT_NEAR(CastRayBelow(room, {1.0, 1.03}, 0.0, 10.0, 0.1).distance, 1.0, 1e-12);
}

}  // namespace
}  // namespace meander::world
