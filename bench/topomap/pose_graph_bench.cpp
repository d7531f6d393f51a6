// Pose graph optimisation time (issue 37: a graph of 3,000 nodes <= 50 ms per loop closure on one
// core): a meander of 3,000 map nodes (30 lanes of 100 nodes, 0.1 m apart, 0.3 m between lanes)
// dead-reckoned with a heading bias, odometry edges along the path, landmark edges from each
// node to its neighbour on the previous lane (as the homing corrections make them), and one loop
// closure back at the start: the whole optimisation that closure sets off (graduated, five solves).
// Run: build/bench/topomap/pose_graph_bench --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/topomap/pose_graph.hpp"

namespace meander::topomap {
namespace {

PoseGraph MeanderGraph(int lanes, int per_lane) {
  std::vector<Pose2> truth;
  for (int l = 0; l < lanes; ++l)
    for (int k = 0; k < per_lane; ++k) {
      const bool back = l % 2 == 1;
      truth.emplace_back(back ? 0.1 * (per_lane - 1 - k) : 0.1 * k, 0.3 * l, back ? kPi : 0.0);
    }
  std::vector<Pose2> odo = {truth.front()};
  for (size_t i = 1; i < truth.size(); ++i) {
    Pose2 step = truth[i - 1].inverse() * truth[i];
    step.theta += 0.005 * std::hypot(step.x, step.y);
    odo.push_back(odo.back() * step);
  }
  PoseGraph g;
  for (const Pose2& p : odo) g.AddNode(p);
  g.Fix(0);
  for (size_t i = 1; i < odo.size(); ++i) g.AddEdge(PoseGraph::OdometryEdge(int(i - 1), int(i), odo[i - 1], odo[i], 0.05));
  for (int l = 1; l < lanes; ++l)
    for (int k = 0; k < per_lane; k += 5) {
      const int i = l * per_lane + k, j = (l - 1) * per_lane + (per_lane - 1 - k);
      PoseGraphEdge e;
      e.kind = PoseGraphEdgeKind::kBearing;
      e.from = j;
      e.to = i;
      const Eigen::Vector2d d = truth[size_t(i)].position() - truth[size_t(j)].position();
      e.bearing = WrapAngle(std::atan2(d.y(), d.x()) - truth[size_t(j)].theta);
      e.orientation = WrapAngle(truth[size_t(i)].theta - truth[size_t(j)].theta);
      e.bearing_information = Eigen::Matrix2d::Identity() / (0.05 * 0.05);
      g.AddEdge(e);
    }
  PoseGraphEdge loop;
  loop.from = 0;
  loop.to = int(odo.size()) - 1;
  loop.relative = truth.front().inverse() * truth.back();
  loop.information = Eigen::Matrix3d::Identity() / (0.02 * 0.02);
  loop.robust = true;
  g.AddEdge(loop);
  return g;
}

void BM_OptimiseAfterALoopClosure(benchmark::State& state) {
  const PoseGraph g = MeanderGraph(30, int(state.range(0)) / 30);
  int iterations = 0;
  for (auto _ : state) {
    const PoseGraphResult r = g.Optimize();
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.final_cost);
  }
  state.counters["nodes"] = g.nodes();
  state.counters["iterations"] = iterations;
}

BENCHMARK(BM_OptimiseAfterALoopClosure)->Arg(300)->Arg(3000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace meander::topomap
