#include "meander/eval/part_experiment.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "meander/localization/particle_filter.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::eval {

HomingFactory NoiseModelHomingFactory(const sim::NoiseModelHomingOptions& options) {
  return [options](const sim::CaptureLog& log, uint64_t seed) -> std::unique_ptr<homing::HomingMethod> {
    return std::make_unique<sim::NoiseModelHoming>(log, options, Rng::ForPurpose(seed, "homing_noise"));
  };
}

PartRunResult RunPartExperiment(const world::FloorPlan& plan, const PartExperimentConfig& config,
                                uint64_t seed, const HomingFactory& make_homing,
                                const world::PanoramicRenderer* renderer,
                                const std::function<void(const meander::PartProgress&)>& on_cycle) {
  // --- world side ---
  const world::RangeSensorOptions range = config.range;
  sim::SimulatedRobot robot(
      plan, config.robot, config.sim, config.start, seed,
      [&plan, range](const Pose2& pose, Rng& rng) { return world::SimulateRangeScan(plan, pose, range, rng); },
      nullptr);
  std::unique_ptr<homing::HomingMethod> homing = make_homing(robot.captures(), seed);
  if (homing->NeedsImages()) {
    if (!renderer) throw std::invalid_argument("RunPartExperiment: the homing method needs a renderer");
    // The renderer carries the camera height in its options (the app copies it from the robot).
    robot.SetCamera([renderer](const Pose2& pose) { return renderer->Render(pose); });
  }

  // --- robot side: it knows its start pose (the dock, §3.1) and nothing else of the world ---
  localization::ParticleFilterOptions filter_options = config.filter;
  if (filter_options.homing_outlier < 0.0) filter_options.homing_outlier = homing->OutlierRate();
  localization::ParticleFilter filter(filter_options, config.robot, config.start,
                                      Rng::ForPurpose(seed, "particle_filter"));
  topomap::TopoMetricMap map;
  topomap::LandmarkSelector landmarks(config.landmarks);
  meander::PartSpec spec = config.spec;
  spec.lane_angle = config.start.theta;
  meander::MeanderPart part(config.part, config.controller, config.robot, spec, robot, filter, map, landmarks,
                            *homing);
  PartRunResult r;
  int last_nodes = 0;
  for (bool more = true; more;) {
    more = part.Step();
    // Also after the last Step: it may still have moved the robot and stored a node.
    if (config.keep_spread && (part.progress().cycles > (r.spread.empty() ? 0 : r.spread.back().step) ||
                               part.progress().nodes != last_nodes)) {
      const localization::ParticleCloud& cloud = filter.cloud();
      const Eigen::Matrix2d cov = cloud.PositionCovariance();
      CloudSpread s;
      s.step = part.progress().cycles;
      s.lane = part.progress().lane;
      s.node = part.progress().nodes != last_nodes;
      last_nodes = part.progress().nodes;
      s.var_x = cov(0, 0);
      s.var_y = cov(1, 1);
      s.cov_xy = cov(0, 1);
      s.area = cloud.EllipseArea();
      r.spread.push_back(s);
    }
    if (more && on_cycle) on_cycle(part.progress());
  }

  // --- evaluation: truth of every node's capture vs the robot's belief there ---
  r.seed = seed;
  std::vector<Eigen::Vector2d> truth, estimate;
  std::vector<int> lane_ids;
  for (const topomap::MapNode& n : map.nodes()) {
    NodeRecord rec;
    rec.lane = n.lane_id;
    rec.truth = robot.captures().Get(n.view.capture_id).true_pose;
    rec.estimate = n.estimate;
    if (config.keep_clouds) rec.cloud = n.cloud;
    truth.push_back(rec.truth.position());
    estimate.push_back(rec.estimate.position());
    lane_ids.push_back(rec.lane);
    r.nodes.push_back(std::move(rec));
  }
  r.measures = ComputeLaneMeasures(truth, estimate, lane_ids, config.part.lane_distance, spec.lane_angle);
  r.true_path = robot.true_path();
  r.estimated_path = part.estimated_path();
  r.lanes = static_cast<int>(part.lanes().size());
  r.cycles = part.progress().cycles;
  r.collisions = robot.collisions();
  r.homing_calls = part.progress().homing_calls;
  r.end_reason = meander::PartEndName(part.end_reason());
  return r;
}

void ParallelFor(int jobs, int threads, const std::function<void(int)>& job,
                 const std::function<void(int)>& on_done) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min(threads, jobs));
  std::atomic<int> next{0};
  std::mutex mutex;
  int finished = 0;
  std::vector<std::exception_ptr> errors(static_cast<size_t>(std::max(jobs, 0)));
  auto worker = [&]() {
    for (int i = next++; i < jobs; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[static_cast<size_t>(i)] = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++finished;
      if (on_done) on_done(finished);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

std::vector<PartRunResult> RunPartExperiments(const world::FloorPlan& plan,
                                              const PartExperimentConfig& config,
                                              const std::vector<uint64_t>& seeds,
                                              const HomingFactory& homing,
                                              const world::PanoramicRenderer* renderer, int threads,
                                              const std::function<void(int)>& on_done) {
  std::vector<PartRunResult> results(seeds.size());
  ParallelFor(
      static_cast<int>(seeds.size()), threads,
      [&](int i) {
        results[static_cast<size_t>(i)] =
            RunPartExperiment(plan, config, seeds[static_cast<size_t>(i)], homing, renderer);
      },
      on_done);
  return results;
}

}  // namespace meander::eval
