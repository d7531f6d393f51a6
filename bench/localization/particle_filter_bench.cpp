// Particle filter costs (paper §3): one homing correction step (3 landmarks × 100 × 100
// particles, the §8.2 superposition regime; the target is ≤ 0.2 ms on one core), its
// parts, and one prediction step. Seeded synthetic clouds in the paper's lane geometry.
//
//   build-*/bench/localization/localization_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/localization/homing_correction.hpp"
#include "meander/localization/map_range_correction.hpp"
#include "meander/localization/odometry_model.hpp"
#include "meander/localization/particle_filter.hpp"
#include "meander/localization/resampling.hpp"

namespace meander::localization {
namespace {

ParticleCloud Cloud(const Pose2& mean, double sd, int n, Rng& rng) {
  std::vector<Particle> ps;
  for (int i = 0; i < n; ++i)
    ps.push_back({mean.x + sd * rng.Normal(), mean.y + sd * rng.Normal(),
                  WrapAngle(mean.theta + 0.5 * sd * rng.Normal()), 1.0 / n});
  return ParticleCloud(std::move(ps));
}

// As the filter stores it in a map node: one correction (three perfect measurements against
// tight clouds) and low-variance resampling, so the cloud holds runs of copies.
ParticleCloud Resampled(const Pose2& mean, int n, Rng& rng) {
  const ParticleCloud prior = Cloud(mean, 0.03, n, rng);
  std::vector<ParticleCloud> refs;
  for (double dx : {-0.3, 0.0, 0.3}) refs.push_back(ParticleCloud::AtPose({mean.x + dx, mean.y - 0.3, 0.0}, n));
  std::vector<LandmarkMeasurement> ms;
  for (const ParticleCloud& r : refs) {
    const Pose2 e = r.Estimate();
    ms.push_back({{true, WrapAngle(std::atan2(e.y - mean.y, e.x - mean.x) - mean.theta),
                   WrapAngle(e.theta - mean.theta), 0.0},
                  &r, HomingCue::kBoth});
  }
  return LowVarianceResample(prior, NormalizeLogWeights(HomingLogWeights(prior, ms, 100.0, 100.0)),
                             rng.Uniform());
}

int Distinct(const ParticleCloud& c) {
  int d = 0;
  for (int j = 0; j < c.size(); ++j)
    d += j == 0 || c[j].x != c[j - 1].x || c[j].y != c[j - 1].y || c[j].theta != c[j - 1].theta;
  return d;
}

struct Scene {
  ParticleCloud current;
  std::vector<ParticleCloud> landmarks;
  std::vector<LandmarkMeasurement> measurements;
  // resampled_landmarks: the landmark clouds as stored in map nodes (with copies); otherwise
  // M distinct particles each, the worst case.
  explicit Scene(int m, bool resampled_landmarks = false) {
    Rng rng(1);
    current = Cloud({1.0, 0.0, 0.0}, 0.03, m, rng);
    for (double x : {0.7, 1.0, 1.3})
      landmarks.push_back(resampled_landmarks ? Resampled({x, 0.3, kPi}, m, rng)
                                              : Cloud({x, 0.3, kPi}, 0.03, m, rng));
    for (const ParticleCloud& l : landmarks) {
      const Pose2 e = l.Estimate();
      homing::HomingMeasurement h{true, std::atan2(e.y, e.x - 1.0), kPi, 0.0};
      measurements.push_back({h, &l, HomingCue::kBoth});
    }
  }
};

// The weights alone (eqs. 6, 7).
void BM_HomingLogWeights(benchmark::State& state) {
  const Scene s(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<double> lw = HomingLogWeights(s.current, s.measurements, 100.0, 100.0);
    benchmark::DoNotOptimize(lw.data());
  }
  state.SetItemsProcessed(state.iterations() * 3 * state.range(0) * state.range(0));
}
BENCHMARK(BM_HomingLogWeights)->Arg(100)->Unit(benchmark::kMicrosecond);

// A whole correction step as the filter runs it: weights, normalisation, resampling, plus the
// filter's bookkeeping (the landmark clouds are copied into the history for §3.6).
void BM_FilterCorrectHoming3x100x100(benchmark::State& state) {
  const Scene s(100);
  ParticleFilterOptions o;
  ParticleFilter f(o, RobotGeometry{}, {1.0, 0.0, 0.0}, Rng(2));
  f.SetCloud(s.current);
  for (auto _ : state) {
    f.CorrectHoming(s.measurements, f.step());
    benchmark::DoNotOptimize(&f.cloud());
  }
}
BENCHMARK(BM_FilterCorrectHoming3x100x100)->Unit(benchmark::kMicrosecond);

// The same with landmark clouds as the filter stores them (resampled: runs of copies).
void BM_HomingLogWeightsResampledLandmarks(benchmark::State& state) {
  const Scene s(100, true);
  double distinct = 0.0;
  for (const ParticleCloud& l : s.landmarks) distinct += Distinct(l);
  for (auto _ : state) {
    std::vector<double> lw = HomingLogWeights(s.current, s.measurements, 100.0, 100.0);
    benchmark::DoNotOptimize(lw.data());
  }
  state.counters["distinct_per_landmark"] = distinct / 3.0;
}
BENCHMARK(BM_HomingLogWeightsResampledLandmarks)->Unit(benchmark::kMicrosecond);

void BM_CompassOnly1x100x100(benchmark::State& state) {
  const Scene s(100);
  LandmarkMeasurement m = s.measurements[0];
  m.cue = HomingCue::kCompass;
  for (auto _ : state) {
    std::vector<double> lw(100, 0.0);
    AddHomingLogWeights(s.current, m, 100.0, 100.0, lw);
    benchmark::DoNotOptimize(lw.data());
  }
}
BENCHMARK(BM_CompassOnly1x100x100)->Unit(benchmark::kMicrosecond);

// The range correction against the robot's own map (map_range_correction.hpp): 100 particles, a
// scan of 8 beams of which 5 hit the walls of a 3 m × 3 m room held in a 5 cm likelihood field.
// Argument 0: the likelihood-field model; 1: the ray-cast beam model (the default), on the same
// field with the wall cells marked occupied (distance 0).
void BM_MapRangeLogWeights(benchmark::State& state) {
  const bool ray_cast = state.range(0) != 0;
  LikelihoodField f;
  f.origin_x = f.origin_y = -1.6;
  f.resolution = 0.05;
  f.width = f.height = 64;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) {
      const double x = f.origin_x + (c + 0.5) * f.resolution, y = f.origin_y + (r + 0.5) * f.resolution;
      const double d = std::min(std::abs(std::abs(x) - 1.5), std::abs(std::abs(y) - 1.5));
      f.distance.push_back(ray_cast && d <= 0.5 * f.resolution + 1e-9 ? 0.0f : float(d));
    }
  MapRangeParameters parameters;
  parameters.ray_cast = ray_cast;
  Rng rng(5);
  const Pose2 truth{0.7, 0.6, 0.3};
  const ParticleCloud cur = Cloud(truth, 0.03, 100, rng);
  RangeScan scan;
  for (double deg : {0.0, 30.0, 60.0, 90.0, 180.0, -90.0, -60.0, -30.0}) {
    const double a = truth.theta + DegToRad(deg);
    double t = 1e9;
    for (double wall : {1.5, -1.5}) {
      if (std::abs(std::cos(a)) > 1e-9 && (wall - truth.x) / std::cos(a) > 0) t = std::min(t, (wall - truth.x) / std::cos(a));
      if (std::abs(std::sin(a)) > 1e-9 && (wall - truth.y) / std::sin(a) > 0) t = std::min(t, (wall - truth.y) / std::sin(a));
    }
    scan.readings.push_back({DegToRad(deg), std::min(t, 1.0), t <= 1.0});
  }
  std::vector<double> lw(100);
  int used = 0;
  for (auto _ : state) {
    std::fill(lw.begin(), lw.end(), 0.0);
    used = AddMapRangeLogWeights(cur, scan, f, parameters, lw);
    benchmark::DoNotOptimize(lw.data());
  }
  state.counters["readings_used"] = used;
}
BENCHMARK(BM_MapRangeLogWeights)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One prediction step of the filter (draws 2M normals, moves M particles, stores the history).
void BM_FilterPredict(benchmark::State& state) {
  ParticleFilterOptions o;
  ParticleFilter f(o, RobotGeometry{}, {0.0, 0.0, 0.0}, Rng(3));
  for (auto _ : state) {
    f.Predict(0.01, 0.0102, o.k_odo);
    benchmark::DoNotOptimize(&f.cloud());
  }
}
BENCHMARK(BM_FilterPredict)->Unit(benchmark::kMicrosecond);

// The prediction arithmetic alone, with pre-drawn normals.
void BM_PredictCloud(benchmark::State& state) {
  ParticleCloud c = ParticleCloud::AtPose({0.0, 0.0, 0.0}, 100);
  Rng rng(4);
  std::vector<double> z(200);
  for (double& v : z) v = rng.Normal();
  for (auto _ : state) {
    PredictCloud(c, 0.01, 0.0102, 0.006, 0.309, z);
    benchmark::DoNotOptimize(c.particles().data());
  }
}
BENCHMARK(BM_PredictCloud)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace meander::localization
