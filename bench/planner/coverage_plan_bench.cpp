// Coverage planning time (issue 36: the whole tour of a 100 m^2 apartment <= 1 s, a replan
// <= 0.2 s) on a synthetic belief: a 10 m x 10 m flat of 0.05 m cells, four rooms and a hall
// through 0.8 m doors, six pieces of furniture, the band along every wall cleaned and map nodes
// along it (as the edge pass leaves the belief).
//   BM_PlanWholeFloor  PlanCoverage over all of it (rooms, directions, cells, the tour);
//   BM_Replan          the same after the lower half of the flat was cleaned (a replan half way).
// Run: build/bench/planner/coverage_plan_bench --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "meander/planner/coverage_planner.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;

struct Flat {
  occupancy::OccupancyGrid2D belief;
  std::vector<Eigen::Vector2d> nodes;
};

void Rect(occupancy::OccupancyGrid2D& g, double x0, double y0, double x1, double y1, CellState s) {
  for (int r = 0; r < g.geometry.height; ++r)
    for (int c = 0; c < g.geometry.width; ++c) {
      const auto p = g.geometry.CellCenter(c, r);
      if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) g.cells[g.geometry.Index(c, r)] = s;
    }
}

Flat MakeFlat() {
  Flat f;
  auto& g = f.belief;
  g.geometry.resolution = 0.05;
  g.geometry.origin_x = g.geometry.origin_y = -0.5;
  g.geometry.width = g.geometry.height = 220;
  g.cells.assign(g.geometry.size(), CellState::kUnknown);
  Rect(g, -0.1, -0.1, 10.1, 10.1, CellState::kOccupied);
  Rect(g, 0.0, 0.0, 10.0, 10.0, CellState::kFree);
  // A hall across the middle (y 4.4-5.6), rooms above and below it, split at x = 5.
  for (double y : {4.35, 5.65}) Rect(g, 0.0, y - 0.05, 10.0, y + 0.05, CellState::kOccupied);
  for (double y0 : {0.0, 5.7}) Rect(g, 4.95, y0, 5.05, y0 + 4.3, CellState::kOccupied);
  for (double x : {2.0, 7.5})
    for (double y : {4.35, 5.65}) Rect(g, x, y - 0.05, x + 0.8, y + 0.05, CellState::kFree);
  const double furniture[6][4] = {{0.0, 0.0, 2.0, 0.6}, {3.0, 2.0, 4.0, 3.0}, {8.0, 0.0, 10.0, 1.8},
                                  {0.0, 8.0, 1.6, 10.0}, {6.5, 7.0, 7.5, 8.0}, {9.4, 6.0, 10.0, 9.0}};
  for (const auto& b : furniture) Rect(g, b[0], b[1], b[2], b[3], CellState::kOccupied);
  // The edge pass's trail: 0.2 m from every obstacle, every 0.1 m.
  for (int r = 0; r < g.geometry.height; r += 2)
    for (int c = 0; c < g.geometry.width; c += 2) {
      const Eigen::Vector2d p = g.geometry.CellCenter(c, r);
      if (g.AtPoint(p) != CellState::kFree) continue;
      bool near = false, touching = false;
      for (double a = 0.0; a < 6.28 && !touching; a += 0.39) {
        const Eigen::Vector2d d(std::cos(a), std::sin(a));
        touching = g.AtPoint(p + 0.15 * d) == CellState::kOccupied;
        near = near || g.AtPoint(p + 0.25 * d) == CellState::kOccupied;
      }
      if (near && !touching) f.nodes.push_back(p);
    }
  return f;
}

occupancy::PortCoverage Cleaned(const Flat& f, double below_y) {
  occupancy::PortCoverage cleaned(f.belief.geometry, 0.3);
  for (const Eigen::Vector2d& n : f.nodes) {
    cleaned.AddPose(Pose2(n.x(), n.y(), 0.0));
    cleaned.AddPose(Pose2(n.x() + 0.01, n.y(), 0.0));
    cleaned.Break();
  }
  for (double y = 0.15; y < below_y; y += 0.3) {
    for (double x = 0.0; x <= 10.0; x += 0.05) cleaned.AddPose(Pose2(x, y, 0.0));
    cleaned.Break();
  }
  return cleaned;
}

void Run(benchmark::State& state, double cleaned_below) {
  const Flat flat = MakeFlat();
  const occupancy::PortCoverage cleaned = Cleaned(flat, cleaned_below);
  CoveragePlanInput in;
  in.belief = &flat.belief;
  in.cleaned = &cleaned;
  in.nodes = flat.nodes;
  in.start = in.end = Eigen::Vector2d(5.5, 5.0);
  in.clearance = 0.165 + 0.02 + 0.05;
  in.way_clearance = 0.19;
  size_t cells = 0;
  for (auto _ : state) {
    const CoveragePlan plan = PlanCoverage(in);
    cells = plan.tour.size();
    benchmark::DoNotOptimize(plan.tour_length_m);
  }
  state.counters["cells"] = double(cells);
}

void BM_PlanWholeFloor(benchmark::State& state) { Run(state, 0.0); }
void BM_Replan(benchmark::State& state) { Run(state, 4.3); }

BENCHMARK(BM_PlanWholeFloor)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replan)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace meander::planner

