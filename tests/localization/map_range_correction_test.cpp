// Range correction against the robot's own occupancy map (likelihood field): the field's
// interpolation, the pull of a turned cloud back onto the walls the map holds, the gate for
// readings of something the map lacks, and the filter's delayed-capable entry point.

#include "meander/localization/map_range_correction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/localization/particle_filter.hpp"
#include "meander/localization/resampling.hpp"

namespace meander::localization {
namespace {

// A room corner as the robot's map holds it: walls x = 0.8 and y = 0.6, the robot at the origin.
constexpr double kWallX = 0.8, kWallY = 0.6;

// The field by hand: per cell centre the distance to the nearer wall line (the occupied cells).
LikelihoodField CornerField() {
  LikelihoodField f;
  f.origin_x = f.origin_y = -1.0;
  f.resolution = 0.05;
  f.width = f.height = 40;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const double x = f.origin_x + (c + 0.5) * f.resolution, y = f.origin_y + (r + 0.5) * f.resolution;
      f.distance.push_back(float(std::min(std::abs(x - kWallX), std::abs(y - kWallY))));
    }
  return f;
}

// The same with the wall cells marked occupied (distance 0), as the robot's map holds them: the
// first cell beyond each wall line (the beams' hits fall there). For ray casting.
LikelihoodField CornerFieldWithWallCells() {
  LikelihoodField f = CornerField();
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const double x = f.origin_x + (c + 0.5) * f.resolution, y = f.origin_y + (r + 0.5) * f.resolution;
      const bool wall_x = x > kWallX && x < kWallX + f.resolution && y < kWallY + f.resolution;
      const bool wall_y = y > kWallY && y < kWallY + f.resolution && x < kWallX + f.resolution;
      if (wall_x || wall_y) f.distance[size_t(r) * size_t(f.width) + size_t(c)] = 0.0f;
    }
  return f;
}

// The true reading of a beam from a pose inside the corner (max range 1 m).
RangeReading Reading(const Pose2& p, double bearing) {
  const double a = p.theta + bearing;
  double t = 1e9;
  if (std::cos(a) > 1e-9) t = std::min(t, (kWallX - p.x) / std::cos(a));
  if (std::sin(a) > 1e-9) t = std::min(t, (kWallY - p.y) / std::sin(a));
  return t <= 1.0 ? RangeReading{bearing, t, true} : RangeReading{bearing, 1.0, false};
}

RangeScan ScanAt(const Pose2& p) {
  RangeScan s;
  for (double deg : {0.0, 30.0, 60.0, 90.0, 180.0, -90.0, -60.0, -30.0}) s.readings.push_back(Reading(p, DegToRad(deg)));
  return s;
}

ParticleCloud Cloud(const Pose2& centre, double sigma_xy, double sigma_theta, int n, uint64_t seed) {
  Rng rng(seed);
  std::vector<Particle> ps;
  for (int i = 0; i < n; ++i)
    ps.push_back({centre.x + sigma_xy * rng.Normal(), centre.y + sigma_xy * rng.Normal(),
                  WrapAngle(centre.theta + sigma_theta * rng.Normal()), 1.0 / n});
  return ParticleCloud(std::move(ps));
}

double HeadingSpread(const ParticleCloud& c) {
  const double m = c.Estimate().theta;
  double s = 0.0;
  for (const Particle& p : c.particles()) s += AngleDiff(p.theta, m) * AngleDiff(p.theta, m);
  return std::sqrt(s / c.size());
}

TEST(LikelihoodField, InterpolatesBetweenCellCentres) {
  const LikelihoodField f = CornerField();
  // Between cell centres on one side of a wall the distance is linear: bilinear is exact.
  for (double x : {0.31, 0.47, 0.52, 0.66})
    EXPECT_NEAR(f.DistanceAt({x, -0.5}, 10.0), kWallX - x, 1e-6) << x;
  // Capped at `far`, and `far` outside the grid.
  EXPECT_DOUBLE_EQ(f.DistanceAt({-0.6, -0.7}, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(f.DistanceAt({5.0, 0.0}, 0.3), 0.3);
}

TEST(MapRangeCorrection, RayCastMeetsTheFirstMappedWall) {
  const LikelihoodField f = CornerFieldWithWallCells();
  // Within the half-cell step of the wall lines.
  EXPECT_NEAR(RayCastRange(f, {0.0, 0.0, 0.0}, 0.0, 1.0), kWallX, 0.5 * f.resolution);
  EXPECT_NEAR(RayCastRange(f, {0.0, 0.0, 0.0}, kPi / 2, 1.0), kWallY, 0.5 * f.resolution);
  EXPECT_EQ(RayCastRange(f, {0.0, 0.0, 0.0}, kPi, 1.0), 1.0);  // no mapped wall behind
}

class MapRangeModel : public ::testing::TestWithParam<bool> {};

TEST_P(MapRangeModel, PullsATurnedCloudBackOntoTheMapsWalls) {
  // The estimate has turned 0.25 rad away (as at the onset of session 7's collapse); the truth
  // sees the corner where the map has it. One scan moves a beam's end point only a few cm along
  // or off a wall, so it takes a few corrections (one every 0.2 m on the way).
  const Pose2 truth{0.0, 0.0, 0.0};
  const ParticleCloud start = Cloud({0.0, 0.0, 0.25}, 0.03, 0.15, 400, 3);
  ParticleCloud cur = start;
  MapRangeParameters params;
  params.ray_cast = GetParam();
  const LikelihoodField field = GetParam() ? CornerFieldWithWallCells() : CornerField();
  for (int k = 0; k < 5; ++k) {
    std::vector<double> lw(400, 0.0);
    EXPECT_GE(AddMapRangeLogWeights(cur, ScanAt(truth), field, params, lw), 3);
    cur = LowVarianceResample(cur, NormalizeLogWeights(lw), 0.5);
  }
  EXPECT_LT(std::abs(cur.Estimate().theta - truth.theta), 0.06) << cur.Estimate().theta;
  EXPECT_LT(HeadingSpread(cur), 0.5 * HeadingSpread(start));
  EXPECT_LT((cur.Estimate().position() - truth.position()).norm(), 0.03);
}

INSTANTIATE_TEST_SUITE_P(FieldAndRayCast, MapRangeModel, ::testing::Values(false, true));

TEST(MapRangeCorrection, SkipsReadingsOfSomethingTheMapDoesNotHold) {
  // An empty map far from the corner: no reading ends near an obstacle it holds, nothing changes.
  LikelihoodField empty = CornerField();
  std::fill(empty.distance.begin(), empty.distance.end(), 5.0f);
  const ParticleCloud cur = Cloud({0.0, 0.0, 0.0}, 0.03, 0.1, 100, 5);
  std::vector<double> lw(100, 0.0);
  EXPECT_EQ(AddMapRangeLogWeights(cur, ScanAt({0.0, 0.0, 0.0}), empty, MapRangeParameters{}, lw), 0);
  for (double v : lw) EXPECT_EQ(v, 0.0);
  // A box 0.3 m before the wall ahead that the map lacks: that reading is gated out, the others
  // still count, and the estimate is not dragged toward the box.
  RangeScan scan = ScanAt({0.0, 0.0, 0.0});
  scan.readings[0].range = 0.5;  // bearing 0: the wall is at 0.8
  std::vector<double> with_box(100, 0.0), without(100, 0.0);
  // The hits at 30°, 60°, 90° and −30° end on the walls; the box's does not.
  EXPECT_EQ(AddMapRangeLogWeights(cur, scan, CornerField(), MapRangeParameters{}, with_box), 4);
  scan.readings.erase(scan.readings.begin());
  EXPECT_EQ(AddMapRangeLogWeights(cur, scan, CornerField(), MapRangeParameters{}, without), 4);
  for (size_t i = 0; i < with_box.size(); ++i) EXPECT_EQ(with_box[i], without[i]) << i;
}

TEST(ParticleFilter, CorrectMapRangeIsDelayCapableAndSkipsUselessScans) {
  for (const bool ray_cast : {true, false}) {  // the default beam model, and the likelihood field
    SCOPED_TRACE(ray_cast ? "ray cast" : "likelihood field");
    const RobotGeometry geometry{};
    ParticleFilterOptions o;
    o.map_ray_cast = ray_cast;
    ParticleFilter f(o, geometry, {0.0, 0.0, 0.0}, Rng(7));
    f.SetCloud(Cloud({0.0, 0.0, 0.2}, 0.02, 0.12, o.num_particles, 11));
    auto field = std::make_shared<const LikelihoodField>(CornerFieldWithWallCells());
    RangeScan misses;
    misses.readings.push_back({0.0, 1.0, false});
    EXPECT_FALSE(f.CorrectMapRange(misses, field, f.step()));
    EXPECT_FALSE(f.CorrectMapRange(ScanAt({0.0, 0.0, 0.0}), nullptr, f.step()));
    const double before = std::abs(f.Estimate().theta);
    for (int k = 0; k < 5; ++k) {
      const StepId capture = f.step();
      f.Predict(0.0, 0.0, 0.0);  // one (motionless) step later: the correction is replayed
      ASSERT_TRUE(f.CorrectMapRange(ScanAt({0.0, 0.0, 0.0}), field, capture));
    }
    EXPECT_LT(std::abs(f.Estimate().theta), 0.5 * before);
  }
}

}  // namespace
}  // namespace meander::localization
