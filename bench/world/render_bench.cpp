// Speed of the panoramic renderer and the range sensors (issue 2, "Benchmarks"): 360x30 and
// 360x60 views in the 60 m² apartment (floorplans/apartment_a.yaml), a full range scan.
// Poses: a fixed, seeded set of free-floor poses (the robot's centre clear of walls), so every
// run measures the same views. Aim: a 360x30 view in <= 0.5 ms on one core.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "meander/core/random.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/floor_plan_loader.hpp"
#include "meander/world/grid_ray_caster.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "meander/world/range_sensor.hpp"

namespace {

using namespace meander;
using namespace meander::world;

const FloorPlan& Apartment() {
  static const FloorPlan plan = LoadFloorPlan(std::string(MEANDER_SOURCE_DIR) + "/floorplans/apartment_a.yaml");
  return plan;
}

// 64 poses on the floor at least 0.2 m from anything at robot height.
const std::vector<Pose2>& Poses() {
  static const std::vector<Pose2> poses = [] {
    const FloorPlan& plan = Apartment();
    Rng rng = Rng::ForPurpose(1, "render_bench");
    std::vector<Pose2> out;
    while (out.size() < 64) {
      const Pose2 p(rng.Uniform(plan.grid.origin_x, plan.grid.x_max()), rng.Uniform(plan.grid.origin_y, plan.grid.y_max()),
                    rng.Uniform(-3.14159, 3.14159));
      int col = 0, row = 0;
      if (!plan.grid.CellOf(p.x, p.y, &col, &row) || plan.BlocksBelow(plan.grid.Index(col, row), 0.1)) continue;
      bool clear = true;
      for (int k = 0; k < 16 && clear; ++k)
        clear = !CastRayBelow(plan, p.position(), k * 3.14159 / 8, 0.2, 0.1).hit;
      if (clear) out.push_back(p);
    }
    return out;
  }();
  return poses;
}

void BM_RenderView(benchmark::State& state) {
  RendererOptions options;
  options.height = static_cast<int>(state.range(0));
  options.samples_azimuth = static_cast<int>(state.range(1));
  options.samples_elevation = static_cast<int>(state.range(2));
  const PanoramicRenderer renderer(Apartment(), options);
  Panorama view;
  size_t i = 0;
  for (auto _ : state) {
    renderer.Render(Poses()[i++ % Poses().size()], &view);
    benchmark::DoNotOptimize(view.pixels.data());
  }
  state.SetLabel("360x" + std::to_string(options.height) + " samples " + std::to_string(options.samples_azimuth) +
                 "x" + std::to_string(options.samples_elevation));
}
// Args: height, sub-rays per column, sub-samples per row. {30, 2, 2} is the default configuration.
BENCHMARK(BM_RenderView)
    ->Args({30, 2, 2})
    ->Args({60, 2, 2})
    ->Args({30, 1, 1})
    ->Args({30, 3, 3})
    ->Args({60, 3, 3})
    ->Unit(benchmark::kMicrosecond);

// The same default view of a textureless apartment: the geometry's share of the time.
void BM_RenderViewUniform(benchmark::State& state) {
  static const FloorPlan plan = [] {
    FloorPlan p = Apartment();
    p.texture.kind = "uniform";
    return p;
  }();
  const PanoramicRenderer renderer(plan, RendererOptions{});
  Panorama view;
  size_t i = 0;
  for (auto _ : state) {
    renderer.Render(Poses()[i++ % Poses().size()], &view);
    benchmark::DoNotOptimize(view.pixels.data());
  }
}
BENCHMARK(BM_RenderViewUniform)->Unit(benchmark::kMicrosecond);

void BM_RenderViewLowPass(benchmark::State& state) {
  RendererOptions options;
  options.low_pass = true;
  const PanoramicRenderer renderer(Apartment(), options);
  Panorama view;
  size_t i = 0;
  for (auto _ : state) {
    renderer.Render(Poses()[i++ % Poses().size()], &view);
    benchmark::DoNotOptimize(view.pixels.data());
  }
}
BENCHMARK(BM_RenderViewLowPass)->Unit(benchmark::kMicrosecond);

void BM_BuildRenderer(benchmark::State& state) {
  for (auto _ : state) {
    PanoramicRenderer renderer(Apartment(), RendererOptions{});
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_BuildRenderer)->Unit(benchmark::kMillisecond);

void BM_RangeScan(benchmark::State& state) {
  const RangeSensorOptions options;  // 8 beams, 1 m
  Rng rng = Rng::ForPurpose(1, "range_bench");
  size_t i = 0;
  for (auto _ : state) {
    RangeScan scan = SimulateRangeScan(Apartment(), Poses()[i++ % Poses().size()], options, rng);
    benchmark::DoNotOptimize(scan.readings.data());
  }
}
BENCHMARK(BM_RangeScan)->Unit(benchmark::kMicrosecond);

}  // namespace
