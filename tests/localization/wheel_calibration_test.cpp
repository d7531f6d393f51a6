// The learned wheel scale (WheelCalibration): from the filter's own corrections to the
// differential scale error of the wheels, and what it buys where corrections stop.

#include "meander/localization/wheel_calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/localization/odometry_model.hpp"
#include "meander/localization/particle_filter.hpp"

namespace meander::localization {
namespace {

const RobotGeometry kGeometry{};

TEST(WheelCalibration, LearnsTheScaleFromNoisyCorrectionsAndIgnoresTurnsAndOutliers) {
  const double axle = kGeometry.axle(), truth = 0.025;
  WheelCalibration cal({}, axle);
  Rng rng(3);
  for (int k = 0; k < 400; ++k) {
    double l = 0.1, r = 0.1;  // 0.1 m forward between corrections
    cal.Apply(l, r);
    cal.AddTravel(l, r);
    // The heading the correction restores: what the scale error turned, plus correction noise.
    const double dtheta = 2.0 * (truth - cal.scale()) * 0.1 / axle + 0.01 * rng.Normal();
    cal.ObserveCorrection(dtheta);
    if (k == 20) {
      EXPECT_EQ(cal.scale(), 0.0);  // 2.1 m: not yet min_distance (3 m)
    }
    if (k % 50 == 0) {
      // A turn on the spot says nothing about the scale, and an outlier is not evidence.
      const double before = cal.scale();
      cal.AddTravel(-0.1, 0.1);
      cal.ObserveCorrection(0.15);
      cal.AddTravel(0.1, 0.1);
      cal.ObserveCorrection(1.0);
      EXPECT_EQ(cal.scale(), before);
    }
  }
  EXPECT_NEAR(cal.scale(), truth, 0.004);
  // Clamped to max_scale.
  WheelCalibration wild({}, axle);
  for (int k = 0; k < 100; ++k) {
    wild.AddTravel(0.1, 0.1);
    wild.ObserveCorrection(0.19);
  }
  EXPECT_EQ(wild.scale(), WheelCalibrationOptions{}.max_scale);
}

// The paper's systematic wheel error (η = ∓0.025): 6 m of lane corrected by perfect homing
// against a row of landmarks, then 2 m with no correction at all (a transit through a room not
// yet mapped). Returns the heading error at the end.
double HeadingErrorAfterUncorrectedStretch(bool calibrate) {
  ParticleFilterOptions o;
  ParticleFilter f(o, kGeometry, {0.0, 0.0, 0.0}, Rng(7));
  if (calibrate) f.EnableWheelCalibration({});
  Pose2 truth{0.0, 0.0, 0.0};
  for (int s = 1; s <= 800; ++s) {
    truth = DiffDriveMotion(truth, 0.01 * 0.975, 0.01 * 1.025, kGeometry.axle());
    f.Predict(0.01, 0.01, o.k_odo);
    if (s <= 600 && s % 10 == 0) {
      std::vector<ParticleCloud> clouds;
      std::vector<LandmarkMeasurement> ms;
      for (double dx : {-0.3, 0.0, 0.3}) clouds.push_back(ParticleCloud::AtPose({truth.x + dx, truth.y + 0.3, 0.0}, 100));
      for (const ParticleCloud& c : clouds) {
        homing::HomingMeasurement m;
        m.valid = true;
        const Pose2 l = c.Estimate();
        m.home_angle = WrapAngle(std::atan2(l.y - truth.y, l.x - truth.x) - truth.theta);
        m.compass = WrapAngle(l.theta - truth.theta);
        ms.push_back({m, &c, HomingCue::kBoth});
      }
      f.CorrectHoming(ms, f.step());
    }
  }
  return std::abs(AngleDiff(f.Estimate().theta, truth.theta));
}

TEST(WheelCalibration, KeepsTheHeadingWhereCorrectionsStop) {
  const double plain = HeadingErrorAfterUncorrectedStretch(false);
  const double calibrated = HeadingErrorAfterUncorrectedStretch(true);
  EXPECT_GT(plain, 0.25);  // 2 m at 0.16 rad/m
  EXPECT_LT(calibrated, 0.08);
}

}  // namespace
}  // namespace meander::localization
