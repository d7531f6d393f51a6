// Planner decision time and OMPL query time on synthetic belief maps (seeded, deterministic):
//   BM_TransitQuery      one OMPL transit query through a 0.8 m door between two rooms;
//   BM_CandidateDecision candidate generation + transit cost map + ranking after one part, the
//                        robot's whole decision minus the OMPL query, on a 6 m x 4 m room of
//                        0.05 m cells (the size of a room's belief map).
//   BM_LeftoverSweep     one sweep plan (PlanLeftoverSweep) over the strips a meander part left
//                        along the walls of the same room, on a 2.5 cm cleaned map.
// Run: build-planner/bench/planner/planner_bench --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/planner/footprint_checker.hpp"
#include "meander/planner/leftover_sweep.hpp"
#include "meander/planner/part_candidate_generator.hpp"
#include "meander/planner/part_ranking.hpp"
#include "meander/planner/transit_planner.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;

occupancy::OccupancyGrid2D Grid(double x0, double y0, double x1, double y1, double res) {
  occupancy::OccupancyGrid2D g;
  g.geometry.resolution = res;
  g.geometry.origin_x = x0;
  g.geometry.origin_y = y0;
  g.geometry.width = int(std::lround((x1 - x0) / res));
  g.geometry.height = int(std::lround((y1 - y0) / res));
  g.cells.assign(g.geometry.size(), CellState::kUnknown);
  return g;
}

void Rect(occupancy::OccupancyGrid2D& g, double x0, double y0, double x1, double y1, CellState s) {
  for (int r = 0; r < g.geometry.height; ++r)
    for (int c = 0; c < g.geometry.width; ++c) {
      const auto p = g.geometry.CellCenter(c, r);
      if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) g.cells[g.geometry.Index(c, r)] = s;
    }
}

void BM_TransitQuery(benchmark::State& state) {
  auto g = Grid(-0.5, -0.5, 6.6, 3.5, 0.05);
  Rect(g, -0.1, -0.1, 6.2, 3.1, CellState::kOccupied);
  Rect(g, 0.0, 0.0, 6.1, 3.0, CellState::kFree);
  Rect(g, 3.0, -0.1, 3.1, 3.1, CellState::kOccupied);
  Rect(g, 3.0, 1.1, 3.1, 1.9, CellState::kFree);
  const FootprintChecker checker(g, 0.165);
  const TransitPlanner planner;
  uint32_t seed = 1;
  int iterations = 0, ok = 0;
  for (auto _ : state) {
    const TransitResult r = planner.Plan(checker, {1.0, 2.7}, {5.0, 2.7}, seed++);
    iterations += r.iterations;
    ok += r.ok();
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["exact"] = benchmark::Counter(ok, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_TransitQuery)->Unit(benchmark::kMillisecond);

void BM_CandidateDecision(benchmark::State& state) {
  auto g = Grid(-0.5, -0.5, 6.5, 4.5, 0.05);
  Rect(g, -0.1, -0.1, 6.1, 4.1, CellState::kOccupied);
  Rect(g, 0.0, 0.0, 6.0, 4.0, CellState::kFree);
  const FootprintChecker checker(g, 0.165);
  occupancy::PortCoverage cleaned(g.geometry, 0.3);
  PlanningView view;
  PlannerPart part;
  int id = 0;
  for (int k = 0; k < 4; ++k) {
    PlannerLane lane;
    lane.lane_id = k;
    const double y = 1.35 + 0.3 * k;
    for (int i = 0; i <= 30; ++i) {
      const double x = k % 2 == 0 ? 1.5 + 0.1 * i : 4.5 - 0.1 * i;
      lane.nodes.push_back({id++, {x, y}});
      cleaned.AddPose({x, y, k % 2 == 0 ? 0.0 : kPi});
    }
    cleaned.Break();
    part.lanes.push_back(lane);
  }
  view.parts = {part};
  view.belief = &g;
  view.checker = &checker;
  view.cleaned = &cleaned;
  const PartCandidateGenerator generator;
  const AreaVsTransitObjective objective;
  for (auto _ : state) {
    const auto cands = generator.Generate(view);
    const TransitCostMap costs(checker, {1.5, 2.25}, 0.04);
    const auto ranked = RankCandidates(cands, costs, objective);
    benchmark::DoNotOptimize(ranked.data());
  }
}
BENCHMARK(BM_CandidateDecision)->Unit(benchmark::kMillisecond);

void BM_LeftoverSweep(benchmark::State& state) {
  auto g = Grid(-0.5, -0.5, 6.5, 4.5, 0.05);
  Rect(g, -0.1, -0.1, 6.1, 4.1, CellState::kOccupied);
  Rect(g, 0.0, 0.0, 6.0, 4.0, CellState::kFree);
  const FootprintChecker checker(g, 0.165);
  occupancy::GridGeometry fine = g.geometry;
  fine.resolution = 0.025;
  fine.width *= 2;
  fine.height *= 2;
  occupancy::PortCoverage cleaned(fine, 0.3);
  // Lanes 0.3 m apart stopping 0.2 m short of every wall: a strip along all 20 m of wall.
  for (double y = 0.35; y <= 3.65; y += 0.3) {
    cleaned.Break();
    for (double x = 0.35; x <= 5.65; x += 0.01) cleaned.AddPose({x, y, 0.0});
  }
  LeftoverSweepOptions o;
  double gain = 0.0;
  for (auto _ : state) {
    const SweepPlan p = PlanLeftoverSweep(g, checker, cleaned, {3.0, 2.0}, {}, o);
    gain = p.gain_m2;
    benchmark::DoNotOptimize(p.path.data());
  }
  state.counters["gain_m2"] = gain;
}
BENCHMARK(BM_LeftoverSweep)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace meander::planner
