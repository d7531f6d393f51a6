// One full meander part of the paper's §8.2 experiment (texture room, 14 lanes, homing noise
// model, regime forward+backward+closest, k_odo = 0.006): simulation, filter, homing and the
// lane measures, one seed per iteration (the seed is the iteration's index, printed as a counter).
//   build/bench/meander/meander_part_bench

#include <benchmark/benchmark.h>

#include "meander/eval/part_experiment.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace {

void BM_FullPartNoiseModel(benchmark::State& state) {
  const meander::world::FloorPlan plan =
      meander::world::LoadFloorPlan(std::string(MEANDER_SOURCE_DIR) + "/floorplans/paper_texture_room.yaml");
  meander::eval::PartExperimentConfig config;
  config.start = *plan.dock;
  config.keep_clouds = false;
  const auto homing = meander::eval::NoiseModelHomingFactory({});
  uint64_t seed = 1;
  double cycles = 0, nodes = 0, homing_calls = 0;
  for (auto _ : state) {
    const meander::eval::PartRunResult r = meander::eval::RunPartExperiment(plan, config, seed++, homing, nullptr);
    benchmark::DoNotOptimize(r.measures.lanedev);
    cycles += r.cycles;
    nodes += static_cast<double>(r.nodes.size());
    homing_calls += r.homing_calls;
  }
  state.counters["cycles"] = benchmark::Counter(cycles, benchmark::Counter::kAvgIterations);
  state.counters["nodes"] = benchmark::Counter(nodes, benchmark::Counter::kAvgIterations);
  state.counters["homing_calls"] = benchmark::Counter(homing_calls, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_FullPartNoiseModel)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
