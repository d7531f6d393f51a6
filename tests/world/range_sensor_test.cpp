#include "meander/world/range_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {
namespace {

RangeSensorOptions Beams(const std::string& bearings) {
  RangeSensorOptions o;
  o.bearings_deg = bearings;
  return o;
}

TEST(RangeSensor, ExpectedRangesAreExactDistancesFromTheCentre) {
  const FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  const Pose2 pose(0.4, 0.7, DegToRad(90.0));  // facing +y
  const RangeScan scan = ExpectedRanges(room, pose, Beams("0,90,180,-90,45"));
  ASSERT_EQ(scan.readings.size(), 5u);
  EXPECT_FALSE(scan.readings[0].hit);  // +y wall at 2.3 m: beyond the 1 m range
  ASSERT_TRUE(scan.readings[1].hit);   // left = -x
  EXPECT_NEAR(scan.readings[1].range, 0.4, 1e-12);
  ASSERT_TRUE(scan.readings[2].hit);  // behind = -y
  EXPECT_NEAR(scan.readings[2].range, 0.7, 1e-12);
  EXPECT_FALSE(scan.readings[3].hit);  // right = +x wall at 3.6 m
  ASSERT_TRUE(scan.readings[4].hit);   // 135 deg world: -x wall at 0.4 / cos 45
  EXPECT_NEAR(scan.readings[4].range, 0.4 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(scan.readings[4].bearing, DegToRad(45.0), 1e-12);
}

TEST(RangeSensor, MeanOfManyReadingsIsTheTrueDistance) {
  const FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  const RangeSensorOptions options = Beams("0");
  const Pose2 pose(3.37, 1.5, 0.0);  // wall at x = 4: true distance 0.63
  Rng rng = Rng::ForPurpose(11, "range_test");
  const int n = 4000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const RangeScan scan = SimulateRangeScan(room, pose, options, rng);
    ASSERT_TRUE(scan.readings[0].hit);
    sum += scan.readings[0].range;
    sum2 += scan.readings[0].range * scan.readings[0].range;
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.63, 3.0 * options.sigma / std::sqrt(double(n)));
  EXPECT_NEAR(stddev, options.sigma, 0.1 * options.sigma);
}

TEST(RangeSensor, NothingBeyondMaxRange) {
  const FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  RangeSensorOptions options;  // the default ring
  options.max_range = 0.8;
  Rng rng = Rng::ForPurpose(3, "range_test");
  int hits = 0, misses = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose2 pose(rng.Uniform(0.2, 3.8), rng.Uniform(0.2, 2.8), rng.Uniform(-kPi, kPi));
    const RangeScan truth = ExpectedRanges(room, pose, options);
    const RangeScan scan = SimulateRangeScan(room, pose, options, rng);
    ASSERT_EQ(scan.readings.size(), 8u);
    for (size_t b = 0; b < scan.readings.size(); ++b) {
      if (scan.readings[b].hit) {
        ++hits;
        EXPECT_LE(scan.readings[b].range, options.max_range);
        EXPECT_GE(scan.readings[b].range, 0.0);
        EXPECT_TRUE(truth.readings[b].hit);
      } else {
        ++misses;
      }
      if (!truth.readings[b].hit) {
        EXPECT_FALSE(scan.readings[b].hit);
      }
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 100);
}

TEST(RangeSensor, SameSeedSameScansAndLegsBlockBeams) {
  FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  AddTable(room, "table", {1.0, 1.0}, {1.8, 2.0}, 0.72, 0.03, 0.06);
  const RangeSensorOptions options = Beams("0");
  // Between the legs the beam passes under the top; in line with a leg it stops there.
  EXPECT_FALSE(ExpectedRanges(room, Pose2(0.5, 1.5, 0.0), options).readings[0].hit);
  const RangeScan leg = ExpectedRanges(room, Pose2(0.5, 1.03, 0.0), options);
  ASSERT_TRUE(leg.readings[0].hit);
  EXPECT_NEAR(leg.readings[0].range, 0.5, 1e-12);
  Rng a = Rng::ForPurpose(5, "range"), b = Rng::ForPurpose(5, "range");
  for (int i = 0; i < 10; ++i) {
    const RangeScan sa = SimulateRangeScan(room, Pose2(0.5, 1.03, 0.1), RangeSensorOptions{}, a);
    const RangeScan sb = SimulateRangeScan(room, Pose2(0.5, 1.03, 0.1), RangeSensorOptions{}, b);
    for (size_t k = 0; k < sa.readings.size(); ++k) EXPECT_EQ(sa.readings[k].range, sb.readings[k].range);
  }
}

TEST(RangeSensor, BadBearingListIsAnInputError) {
  EXPECT_THROW(Beams("0,abc").BearingsRadians(), InputError);
  EXPECT_THROW(Beams("").BearingsRadians(), InputError);
  EXPECT_THROW(Beams("0,,90").BearingsRadians(), InputError);
  EXPECT_THROW(Beams("400").BearingsRadians(), InputError);
  EXPECT_EQ(Beams(" 0, 90 ,-45").BearingsRadians().size(), 3u);
}

}  // namespace
}  // namespace meander::world
