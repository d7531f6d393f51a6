// The particle filter as a whole (paper §3): the delayed correction scheme (§3.6) against a
// hand-written pipeline of the pure functions, and a small closed loop against a simulated truth.

#include "meander/localization/particle_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/localization/odometry_model.hpp"
#include "meander/localization/resampling.hpp"

namespace meander::localization {
namespace {

const RobotGeometry kGeometry{};

homing::HomingMeasurement Perfect(const Pose2& current, const Pose2& landmark) {
  homing::HomingMeasurement m;
  m.valid = true;
  m.home_angle = WrapAngle(std::atan2(landmark.y - current.y, landmark.x - current.x) - current.theta);
  m.compass = WrapAngle(landmark.theta - current.theta);
  return m;
}

ParticleCloud LandmarkAt(const Pose2& p, int n) {
  ParticleCloud c = ParticleCloud::AtPose(p, n);
  return c;
}

void ExpectSameCloud(const ParticleCloud& a, const ParticleCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].y, b[i].y) << i;
    EXPECT_EQ(a[i].theta, b[i].theta) << i;
    EXPECT_EQ(a[i].w, b[i].w) << i;
  }
}

// The reference: the same random stream consumed in the same order by the pure functions.
struct Manual {
  Rng rng;
  ParticleCloud cloud;
  double axle = kGeometry.axle();
  std::vector<double> Draw(int m) {
    std::vector<double> z(2 * static_cast<size_t>(m));
    for (double& v : z) v = rng.Normal();
    return z;
  }
  void Predict(ParticleCloud& c, double dl, double dr, double k, const std::vector<double>& z) const {
    PredictCloud(c, dl, dr, k, axle, z);
  }
  static void Correct(ParticleCloud& c, std::span<const LandmarkMeasurement> ms, double u) {
    std::vector<double> lw(static_cast<size_t>(c.size()));
    for (int i = 0; i < c.size(); ++i) lw[static_cast<size_t>(i)] = std::log(c[i].w);
    for (const LandmarkMeasurement& m : ms) AddHomingLogWeights(c, m, 100.0, 100.0, lw);
    c = LowVarianceResample(c, NormalizeLogWeights(lw), u);
  }
};

TEST(ParticleFilter, DelayZeroIsTheImmediateCorrection) {
  ParticleFilterOptions o;
  const Pose2 start{0.0, 0.0, 0.0};
  ParticleFilter f(o, kGeometry, start, Rng(5));
  Manual ref{Rng(5), ParticleCloud::AtPose(start, o.num_particles)};
  const ParticleCloud lm = LandmarkAt({0.5, 0.3, kPi}, 100);
  const std::vector<LandmarkMeasurement> ms{{Perfect({0.1, 0.0, 0.0}, lm.Estimate()), &lm, HomingCue::kBoth}};
  for (int s = 1; s <= 25; ++s) {
    f.Predict(0.01, 0.0105, o.k_odo);
    const std::vector<double> z = ref.Draw(o.num_particles);
    ref.Predict(ref.cloud, 0.01, 0.0105, o.k_odo, z);
    if (s % 10 == 0) {
      ASSERT_TRUE(f.CorrectHoming(ms, f.step()));
      Manual::Correct(ref.cloud, ms, ref.rng.Uniform());
    }
  }
  ExpectSameCloud(f.cloud(), ref.cloud);
}

TEST(ParticleFilter, DelayedCorrectionReplaysTheStoredOdometry) {
  // Capture at step 10, result at step 12 (§3.6: 2 steps): the correction is applied to the
  // step-10 cloud, then steps 11 and 12 are predicted again with their own draws.
  ParticleFilterOptions o;
  const Pose2 start{0.0, 0.0, 0.0};
  ParticleFilter f(o, kGeometry, start, Rng(8));
  Manual ref{Rng(8), ParticleCloud::AtPose(start, o.num_particles)};
  const ParticleCloud lm = LandmarkAt({0.3, 0.3, kPi}, 100);
  const std::vector<LandmarkMeasurement> ms{{Perfect({0.1, 0.0, 0.0}, lm.Estimate()), &lm, HomingCue::kBoth}};
  std::vector<std::vector<double>> zs;
  StepId capture = -1;
  for (int s = 1; s <= 12; ++s) {
    f.Predict(0.01, 0.011, o.k_odo);
    zs.push_back(ref.Draw(o.num_particles));
    if (s == 10) capture = f.step();
  }
  ASSERT_EQ(capture, 10);
  const ParticleCloud uncorrected_now = f.cloud();
  ASSERT_TRUE(f.CorrectHoming(ms, capture));
  for (int s = 1; s <= 10; ++s) ref.Predict(ref.cloud, 0.01, 0.011, o.k_odo, zs[static_cast<size_t>(s - 1)]);
  Manual::Correct(ref.cloud, ms, ref.rng.Uniform());
  ExpectSameCloud(f.CloudAt(10), ref.cloud);
  for (int s = 11; s <= 12; ++s) ref.Predict(ref.cloud, 0.01, 0.011, o.k_odo, zs[static_cast<size_t>(s - 1)]);
  ExpectSameCloud(f.cloud(), ref.cloud);
  // And the correction did change the current cloud.
  EXPECT_GT(std::abs(uncorrected_now.Estimate().y - f.Estimate().y) +
                std::abs(uncorrected_now.Estimate().x - f.Estimate().x),
            1e-6);
}

TEST(ParticleFilter, LateCorrectionKeepsLaterOnes) {
  // A range correction applied at step 12, then a homing result for step 10 arrives: the replay
  // must re-apply the step-12 correction (with its own resampling draw).
  ParticleFilterOptions o;
  ParticleFilter f(o, kGeometry, {0, 0, 0}, Rng(2));
  Manual ref{Rng(2), ParticleCloud::AtPose({0, 0, 0}, o.num_particles)};
  const WallLine wall{{0.0, 0.5}, {1.0, 0.0}};
  RangeScan scan;
  scan.readings.push_back({kPi / 2, 0.5, true});
  const ParticleCloud lm = LandmarkAt({0.3, 0.3, kPi}, 100);
  const std::vector<LandmarkMeasurement> ms{{Perfect({0.1, 0.0, 0.0}, lm.Estimate()), &lm, HomingCue::kBoth}};
  std::vector<std::vector<double>> zs;
  for (int s = 1; s <= 12; ++s) {
    f.Predict(0.01, 0.01, o.k_odo);
    zs.push_back(ref.Draw(o.num_particles));
  }
  ASSERT_TRUE(f.CorrectRange(scan, wall, 12));
  const double u_range = ref.rng.Uniform();
  ASSERT_TRUE(f.CorrectHoming(ms, 10));
  const double u_homing = ref.rng.Uniform();

  for (int s = 1; s <= 10; ++s) ref.Predict(ref.cloud, 0.01, 0.01, o.k_odo, zs[static_cast<size_t>(s - 1)]);
  Manual::Correct(ref.cloud, ms, u_homing);
  for (int s = 11; s <= 12; ++s) ref.Predict(ref.cloud, 0.01, 0.01, o.k_odo, zs[static_cast<size_t>(s - 1)]);
  std::vector<double> lw(static_cast<size_t>(ref.cloud.size()));
  for (int i = 0; i < ref.cloud.size(); ++i) lw[static_cast<size_t>(i)] = std::log(ref.cloud[i].w);
  AddRangeLogWeights(ref.cloud, scan, wall, o.sigma_range, o.range_max, o.range_gate, lw);
  ref.cloud = LowVarianceResample(ref.cloud, NormalizeLogWeights(lw), u_range);
  ExpectSameCloud(f.cloud(), ref.cloud);
}

TEST(ParticleFilter, SameSeedSameBytesOtherSeedOtherCloud) {
  const ParticleCloud lm = LandmarkAt({0.5, 0.3, kPi}, 100);
  const std::vector<LandmarkMeasurement> ms{{Perfect({0.1, 0.0, 0.0}, lm.Estimate()), &lm, HomingCue::kBoth}};
  auto run = [&](uint64_t seed) {
    ParticleFilter f(ParticleFilterOptions{}, kGeometry, {0, 0, 0}, Rng(seed));
    for (int s = 1; s <= 30; ++s) {
      f.Predict(0.01, 0.0103, 0.006);
      if (s % 10 == 0) f.CorrectHoming(ms, f.step());
    }
    return f.cloud();
  };
  const ParticleCloud a = run(17), b = run(17), c = run(18);
  ExpectSameCloud(a, b);
  EXPECT_NE(a[0].x, c[0].x);
}

TEST(ParticleFilter, HistoryBoundsAndInvalidInput) {
  ParticleFilterOptions o;
  o.history_steps = 3;
  ParticleFilter f(o, kGeometry, {0, 0, 0}, Rng(1));
  for (int s = 0; s < 5; ++s) f.Predict(0.01, 0.01, o.k_odo);
  EXPECT_EQ(f.step(), 5);
  EXPECT_TRUE(f.InHistory(2));
  EXPECT_FALSE(f.InHistory(1));
  const ParticleCloud lm = LandmarkAt({0.3, 0.3, kPi}, 100);
  const std::vector<LandmarkMeasurement> ms{{Perfect({0.05, 0.0, 0.0}, lm.Estimate()), &lm, HomingCue::kBoth}};
  EXPECT_THROW(f.CorrectHoming(ms, 1), std::out_of_range);
  EXPECT_THROW(f.CorrectHoming(ms, 6), std::out_of_range);
  const std::vector<LandmarkMeasurement> invalid{{homing::HomingMeasurement{}, &lm, HomingCue::kBoth}};
  const ParticleCloud before = f.cloud();
  EXPECT_FALSE(f.CorrectHoming(invalid, 5));
  ExpectSameCloud(before, f.cloud());

  homing::HomingMeasurement nan_result{true, std::nan(""), 0.0, 0.0};
  const std::vector<LandmarkMeasurement> broken{{nan_result, &lm, HomingCue::kBoth}};
  EXPECT_FALSE(f.CorrectHoming(broken, 5));
  ExpectSameCloud(before, f.cloud());
  RangeScan misses;
  misses.readings.push_back({kPi / 2, 0.4, false});
  misses.readings.push_back({kPi / 2, std::nan(""), true});
  EXPECT_FALSE(f.CorrectRange(misses, WallLine{}, 5));
  ExpectSameCloud(before, f.cloud());

  ParticleFilterOptions bad;
  bad.num_particles = 0;
  EXPECT_THROW(ParticleFilter(bad, kGeometry, {0, 0, 0}, Rng(1)), InputError);
}

// A straight lane next to a previous lane of well-known landmarks; the truth drifts with the
// paper's systematic wheel errors (η = ∓0.025, eqs. 8–9), the filter sees the commanded
// distances and gets perfect homing results, immediately or two steps late.
double FinalError(int delay, bool correct) {
  ParticleFilterOptions o;
  ParticleFilter f(o, kGeometry, {0.0, 0.0, 0.0}, Rng(42));
  std::vector<ParticleCloud> lane;
  for (int k = 0; k <= 25; ++k) lane.push_back(ParticleCloud::AtPose({0.1 * k, 0.3, kPi}, 100));
  Pose2 truth{0.0, 0.0, 0.0};
  std::vector<std::pair<StepId, Pose2>> pending;
  for (int s = 1; s <= 200; ++s) {
    truth = DiffDriveMotion(truth, 0.01 * 0.975, 0.01 * 1.025, kGeometry.axle());
    f.Predict(0.01, 0.01, o.k_odo);
    if (correct && s % 10 == 0) pending.emplace_back(f.step(), truth);
    for (auto it = pending.begin(); it != pending.end();) {
      if (f.step() - it->first < delay) {
        ++it;
        continue;
      }
      // Closest, 3rd forward and 3rd backward of the capture estimate (the true capture pose
      // gives the measurement; the choice uses only the belief).
      const Pose2 e = f.CloudAt(it->first).Estimate();
      const int c = std::clamp(static_cast<int>(std::lround(e.x / 0.1)), 0, 25);
      std::vector<LandmarkMeasurement> ms;
      for (int k : {c - 3, c, c + 3}) {
        if (k < 0 || k > 25) continue;
        ms.push_back({Perfect(it->second, lane[static_cast<size_t>(k)].Estimate()), &lane[static_cast<size_t>(k)], HomingCue::kBoth});
      }
      f.CorrectHoming(ms, it->first);
      it = pending.erase(it);
    }
  }
  return f.Estimate().DistanceTo(truth);
}

TEST(ParticleFilter, CorrectionsKeepTheEstimateOnTheTruthWithDelayZeroAndTwo) {
  const double none = FinalError(0, false);
  const double immediate = FinalError(0, true);
  const double delayed = FinalError(2, true);
  EXPECT_GT(none, 0.1);  // pure odometry with a 5 % wheel difference drifts far
  EXPECT_LT(immediate, 0.03);
  EXPECT_LT(delayed, 0.03);
}

// A cloud spread evenly over ±0.8 rad of heading at one position: some of its particles lie
// wherever a false compass points.
ParticleCloud SpreadInHeading(const Pose2& centre, int n) {
  std::vector<Particle> p(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    p[static_cast<size_t>(i)] = {centre.x, centre.y, WrapAngle(centre.theta - 0.8 + 1.6 * i / (n - 1)), 1.0 / n};
  return ParticleCloud(std::move(p));
}

// The compass gate (options().homing_compass_gate): a measurement 0.7 rad off the predicted
// compass turns an ungated cloud onto it, a gated one not at all, until the release lets one in.
TEST(ParticleFilter, CompassGateKeepsAFalseCompassOutUntilTheRelease) {
  const Pose2 truth{1.0, 1.0, 0.0};
  const Pose2 landmark_pose{1.5, 1.0, 0.0};
  const ParticleCloud landmark = LandmarkAt(landmark_pose, 100);
  // What a robot turned to θ = −0.7 would have measured: home vector and compass both 0.7 off.
  const homing::HomingMeasurement false_match = Perfect({truth.x, truth.y, -0.7}, landmark_pose);
  const LandmarkMeasurement m{false_match, &landmark, HomingCue::kBoth};

  auto run = [&](double gate, int release, int corrections) {
    ParticleFilterOptions o;
    o.homing_compass_gate = gate;
    o.homing_gate_release = release;
    o.homing_outlier = 0.05;
    ParticleFilter f(o, kGeometry, truth, Rng(5));
    f.SetCloud(SpreadInHeading(truth, 100));
    for (int k = 0; k < corrections; ++k) f.CorrectHoming(std::span(&m, 1), f.step());
    return std::pair{f.Estimate().theta, f.homing_gated()};
  };
  const auto [ungated, none] = run(0.0, 20, 1);
  EXPECT_LT(ungated, -0.5);  // one false match turned the estimate most of the way
  EXPECT_EQ(none, 0);
  const auto [gated, three] = run(0.4, 20, 3);
  EXPECT_NEAR(gated, 0.0, 1e-9);  // not applied: the spread cloud is untouched
  EXPECT_EQ(three, 3);
  const auto [released, kept] = run(0.4, 3, 4);
  EXPECT_LT(released, -0.5);  // the fourth in a row is applied
  EXPECT_EQ(kept, 3);

  // A measurement within the gate is applied as without one.
  const homing::HomingMeasurement near = Perfect({truth.x, truth.y, -0.2}, landmark_pose);
  const LandmarkMeasurement n{near, &landmark, HomingCue::kBoth};
  ParticleFilterOptions o;
  o.homing_compass_gate = 0.4;
  ParticleFilter f(o, kGeometry, truth, Rng(5));
  f.SetCloud(SpreadInHeading(truth, 100));
  EXPECT_TRUE(f.CorrectHoming(std::span(&n, 1), f.step()));
  EXPECT_LT(f.Estimate().theta, -0.1);
  EXPECT_EQ(f.homing_gated(), 0);
}

// home_vector_min_distance: against a landmark 5 cm away only the compass is used, so a home
// angle a quarter turn off moves the cloud without the option and not at all with it.
TEST(ParticleFilter, ANearLandmarkGivesTheCompassOnly) {
  std::vector<Particle> grid;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) grid.push_back({0.95 + 0.01 * i, 0.95 + 0.01 * j, 0.0, 0.01});
  const Pose2 landmark_pose{1.05, 1.0, 0.0};
  const ParticleCloud landmark = LandmarkAt(landmark_pose, 100);
  homing::HomingMeasurement m = Perfect({1.0, 1.0, 0.0}, landmark_pose);
  m.home_angle = kPi / 2;  // truly due east (0); min-warping at 5 cm says north
  const LandmarkMeasurement lm{m, &landmark, HomingCue::kBoth};
  auto after = [&](double min_distance) {
    ParticleFilterOptions o;
    o.home_vector_min_distance = min_distance;
    ParticleFilter f(o, kGeometry, {1.0, 1.0, 0.0}, Rng(3));
    f.SetCloud(ParticleCloud(grid));
    const Pose2 before = f.Estimate();
    EXPECT_TRUE(f.CorrectHoming(std::span(&lm, 1), f.step()));
    return f.Estimate().DistanceTo(before);
  };
  EXPECT_GT(after(0.0), 0.01);        // the home angle pulled the cloud toward x = 1.05, y < 1
  EXPECT_NEAR(after(0.15), 0.0, 1e-12);  // compass only: equal headings, equal weights, no move
  EXPECT_GT(after(0.04), 0.01);       // 5 cm is beyond a 4 cm threshold: both cues again
}

// homing_unexplained_release: a cloud that is 0.8 rad off in heading, tight, so that correct
// homing results are more than the mixture's reach from every particle. Without the release they
// are all taken as outliers and the heading stays off for good; with it, after 10 in a row the
// cloud is widened and the next results pull it toward the truth.
TEST(ParticleFilter, ResultsNoParticleExplainsWidenTheCloudAfterTheRelease) {
  const Pose2 truth{1.0, 1.0, 0.0};
  const Pose2 landmark_pose{1.5, 1.3, 0.0};
  const ParticleCloud landmark = LandmarkAt(landmark_pose, 100);
  const LandmarkMeasurement m{Perfect(truth, landmark_pose), &landmark, HomingCue::kBoth};
  auto run = [&](int release) {
    ParticleFilterOptions o;
    o.homing_outlier = 0.05;
    o.homing_unexplained_release = release;
    ParticleFilter f(o, kGeometry, truth, Rng(7));
    std::vector<Particle> p(100);
    for (int i = 0; i < 100; ++i) p[size_t(i)] = {truth.x, truth.y, 0.8 + 0.04 * (i / 99.0 - 0.5), 0.01};
    f.SetCloud(ParticleCloud(std::move(p)));
    for (int k = 0; k < 30; ++k) {
      f.Predict(0.0, 0.0, 0.0);
      f.CorrectHoming(std::span(&m, 1), f.step());
    }
    return std::pair{std::abs(f.Estimate().theta), f.homing_releases()};
  };
  const auto [off, none] = run(0);
  EXPECT_GT(off, 0.75);
  EXPECT_EQ(none, 0);
  const auto [corrected, releases] = run(10);
  EXPECT_LT(corrected, 0.4) << releases << " releases";
  EXPECT_GE(releases, 1);
}

}  // namespace
}  // namespace meander::localization
