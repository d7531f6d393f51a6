// Min-warping speed per image pair (paper §2: under 10 ms for 360×30 with the ±π/4 window, SSE2
// on a 2013 i7). Views from the analytic circular room of the tests; seeded, so every run times
// the same work. Arguments: image height (width 360), implementation 0 = reference,
// 1 = portable, 2 = fast (AVX2 when the CPU has it).
//
//   build-minwarp/bench/homing/min_warp_bench --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include "meander/homing/min_warp.hpp"
#include "meander/homing/min_warp_homing.hpp"
#include "meander/homing/place_signature.hpp"
#include "testing/circular_room.hpp"

namespace meander::homing {
namespace {

const char* kImpl[] = {"reference", "portable", "fast"};

struct Pair {
  Panorama snapshot, current;
};

Pair MakePair(int height) {
  const testing::CircularRoom room(2.5, 17);
  return {room.Render(Pose2(0.1, -0.2, 0.4), 360, height, 1), room.Render(Pose2(0.45, 0.05, -0.3), 360, height, 1)};
}

MinWarpOptions Options(int impl) {
  MinWarpOptions o;
  o.implementation = kImpl[impl];
  return o;
}

void BM_BuildScalePlanes(benchmark::State& state) {
  const Pair p = MakePair(static_cast<int>(state.range(0)));
  const MinWarpOptions o = Options(static_cast<int>(state.range(1)));
  const auto geometry = BuildMinWarpGeometry(360, o);
  ScalePlaneStack stack;
  for (auto _ : state) {
    BuildScalePlanesInto(p.snapshot, p.current, o, geometry, stack);
    benchmark::DoNotOptimize(stack.Row(0, 0, 0));
  }
  // Multiply-accumulates of the column dot products: scales × W² × H.
  state.counters["MAC/s"] = benchmark::Counter(double(stack.num_scales()) * 360 * 360 * state.range(0),
                                               benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(kImpl[state.range(1)]);
}

void Search(benchmark::State& state, bool windowed) {
  const Pair p = MakePair(static_cast<int>(state.range(0)));
  const MinWarpOptions o = Options(static_cast<int>(state.range(1)));
  const ScalePlaneStack stack = BuildScalePlanes(p.snapshot, p.current, o);
  const SearchWindow win = windowed ? MakeSearchWindow(o, HomingPrediction{2.8, 0.7}) : FullSearchWindow(o);
  for (auto _ : state) {
    MinWarpResult r = MinWarp(stack, o, win);
    benchmark::DoNotOptimize(r.best_sum);
  }
  // Candidate comparisons (one min each): hypotheses × (x, y) pairs per hypothesis.
  state.counters["min/s"] =
      benchmark::Counter(double(win.alpha_count) * win.psi_count * stack.geometry().candidates_per_hypothesis,
                         benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(kImpl[state.range(1)]);
}

void BM_SearchWindow(benchmark::State& state) { Search(state, true); }
void BM_SearchFull(benchmark::State& state) { Search(state, false); }

void HomePair(benchmark::State& state, bool windowed) {
  const Pair p = MakePair(static_cast<int>(state.range(0)));
  const MinWarpOptions o = Options(static_cast<int>(state.range(1)));
  const auto geometry = BuildMinWarpGeometry(360, o);
  ScalePlaneStack stack;
  const SearchWindow win = windowed ? MakeSearchWindow(o, HomingPrediction{2.8, 0.7}) : FullSearchWindow(o);
  for (auto _ : state) {
    BuildScalePlanesInto(p.snapshot, p.current, o, geometry, stack);
    MinWarpResult r = MinWarp(stack, o, win);
    benchmark::DoNotOptimize(r.best_sum);
  }
  state.SetLabel(kImpl[state.range(1)]);
}

// One whole pair as the particle filter pays it: table building plus search, memory reused.
void BM_HomePairWindow(benchmark::State& state) { HomePair(state, true); }
void BM_HomePairFull(benchmark::State& state) { HomePair(state, false); }

// The pair from its two prepared halves (PreparedView): what MinWarpHoming pays when both views
// are in its cache, the dot products alone.
void BM_BuildScalePlanesPrepared(benchmark::State& state) {
  const Pair p = MakePair(static_cast<int>(state.range(0)));
  const MinWarpOptions o = Options(static_cast<int>(state.range(1)));
  const auto geometry = BuildMinWarpGeometry(360, o);
  const auto a = PrepareView(p.snapshot, ViewRole::kSnapshot, o, geometry);
  const auto b = PrepareView(p.current, ViewRole::kCurrent, o, geometry);
  ScalePlaneStack stack;
  for (auto _ : state) {
    BuildScalePlanesInto(*a, *b, o, stack);
    benchmark::DoNotOptimize(stack.Row(0, 0, 0));
  }
  state.SetLabel(kImpl[state.range(1)]);
}

// A step of the particle filter with min-warping: one current view against three landmarks, each
// landmark's view already seen once (in the cache), the window search; per landmark.
void BM_MinWarpHomingThreeLandmarks(benchmark::State& state) {
  const testing::CircularRoom room(2.5, 17);
  const MinWarpOptions o = Options(2);
  MinWarpHoming homing(o);
  std::vector<View> landmarks;
  for (double x : {-0.3, 0.0, 0.3}) {
    View v;
    v.image = std::make_shared<Panorama>(room.Render(Pose2(x, 0.3, 0.0), 360, 30, 1));
    landmarks.push_back(v);
  }
  std::vector<View> currents;
  for (int k = 0; k < 16; ++k) {
    View v;
    v.image = std::make_shared<Panorama>(room.Render(Pose2(-0.2 + 0.03 * k, 0.0, 0.05 * k), 360, 30, 1));
    currents.push_back(v);
  }
  size_t k = 0;
  for (auto _ : state) {
    const View& current = currents[k++ % currents.size()];
    for (const View& lm : landmarks) {
      const HomingMeasurement m = homing.Home(lm, current, HomingPrediction{1.6, 0.0});
      benchmark::DoNotOptimize(m.compass);
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 3);
}

void BM_PlaceSignature(benchmark::State& state) {
  const Pair p = MakePair(30);
  for (auto _ : state) {
    const std::vector<float> s = PlaceSignature(p.current);
    benchmark::DoNotOptimize(s.data());
  }
}

void Args(benchmark::internal::Benchmark* b, bool with_reference) {
  for (int h : {30, 48, 60})
    for (int impl = with_reference ? 0 : 1; impl < 3; ++impl) b->Args({h, impl});
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_BuildScalePlanes)->Apply([](auto* b) { Args(b, true); });
BENCHMARK(BM_SearchWindow)->Apply([](auto* b) { Args(b, true); });
BENCHMARK(BM_SearchFull)->Apply([](auto* b) { Args(b, false); })->Args({30, 0});
BENCHMARK(BM_HomePairWindow)->Apply([](auto* b) { Args(b, false); });
BENCHMARK(BM_HomePairFull)->Apply([](auto* b) { Args(b, false); });
BENCHMARK(BM_BuildScalePlanesPrepared)->Apply([](auto* b) { Args(b, false); });
BENCHMARK(BM_MinWarpHomingThreeLandmarks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaceSignature)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace meander::homing
