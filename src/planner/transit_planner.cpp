#include "meander/planner/transit_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <vector>

#include "meander/core/random.hpp"

namespace meander::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// Uniform sampling of the R² box from our own portable generator.
class SeededBoxSampler : public ob::StateSampler {
 public:
  SeededBoxSampler(const ob::StateSpace* space, uint64_t seed)
      : ob::StateSampler(space), rng_(Rng::ForPurpose(seed, "transit_sampler")) {
    bounds_ = space->as<ob::RealVectorStateSpace>()->getBounds();
  }
  void sampleUniform(ob::State* state) override {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 2; ++i) s->values[i] = rng_.Uniform(bounds_.low[i], bounds_.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 2; ++i)
      s->values[i] = std::clamp(rng_.Uniform(n->values[i] - distance, n->values[i] + distance), bounds_.low[i],
                                bounds_.high[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const auto* m = mean->as<ob::RealVectorStateSpace::StateType>();
    for (int i = 0; i < 2; ++i)
      s->values[i] = std::clamp(rng_.Normal(m->values[i], stdDev), bounds_.low[i], bounds_.high[i]);
  }

 private:
  ob::RealVectorBounds bounds_{2};
  Rng rng_;
};

// Motions are checked by exactly the function that checks the final path (FootprintChecker's
// segment test), so that OMPL and our own dense check can never disagree on a segment.
class FootprintMotionValidator : public ob::MotionValidator {
 public:
  FootprintMotionValidator(const ob::SpaceInformationPtr& si, const FootprintChecker& checker, double margin)
      : ob::MotionValidator(si), checker_(checker), margin_(margin) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checker_.IsSegmentValid(XY(s1), XY(s2), margin_);
    if (!ok) ++invalid_;
    ++valid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector2d a = XY(s1), b = XY(s2);
    const double len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / (0.25 * checker_.geometry().resolution))));
    for (int i = 0; i <= n; ++i) {
      if (!checker_.IsValid(a + (b - a) * (double(i) / n), margin_)) {
        const double t = std::max(0.0, double(i - 1) / n);
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
        last_valid.second = t;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  static Eigen::Vector2d XY(const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return {v->values[0], v->values[1]};
  }
  const FootprintChecker& checker_;
  double margin_;
};

// OMPL keeps these generators protected; subclasses seed them per query.
class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
};
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// The cheapest 8-connected path over belief cells valid with `margin` from s's cell to g's cell
// (A*, a diagonal step only with both side cells valid), as s, the cell centres between, g; empty
// when there is none or s or g does not join its cell's centre by a valid segment. A step costs
// its length, times 1 + weight x the mean share of its two cells when share is given (the
// Euclidean heuristic stays admissible: no step costs less than its length).
std::vector<Eigen::Vector2d> GridPath(const FootprintChecker& checker, const Eigen::Vector2d& s,
                                      const Eigen::Vector2d& g, double margin,
                                      const std::vector<float>* share = nullptr, double weight = 0.0) {
  const auto& geo = checker.geometry();
  int sc = 0, sr = 0, gc = 0, gr = 0;
  geo.CellOf(s.x(), s.y(), &sc, &sr);
  geo.CellOf(g.x(), g.y(), &gc, &gr);
  if (!geo.Contains(sc, sr) || !geo.Contains(gc, gr)) return {};
  auto valid = [&](int c, int r) { return geo.Contains(c, r) && checker.IsValid(geo.CellCenter(c, r), margin); };
  if (!valid(sc, sr) || !valid(gc, gr)) return {};
  const size_t n = size_t(geo.width) * size_t(geo.height);
  std::vector<float> cost(n, std::numeric_limits<float>::infinity());
  std::vector<long> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Item = std::pair<float, size_t>;  // (cost + heuristic, cell)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const Eigen::Vector2d goal_centre = geo.CellCenter(gc, gr);
  auto h = [&](int c, int r) { return float((geo.CellCenter(c, r) - goal_centre).norm()); };
  const size_t start = geo.Index(sc, sr), target = geo.Index(gc, gr);
  cost[start] = 0.0f;
  open.push({h(sc, sr), start});
  const float res = float(geo.resolution), diag = float(std::sqrt(2.0) * geo.resolution);
  while (!open.empty()) {
    const size_t i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == target) break;
    const int c = int(i % size_t(geo.width)), r = int(i / size_t(geo.width));
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dc == 0 && dr == 0) || !valid(c + dc, r + dr)) continue;
        if (dc != 0 && dr != 0 && !(valid(c + dc, r) && valid(c, r + dr))) continue;
        const size_t j = geo.Index(c + dc, r + dr);
        float step = dc != 0 && dr != 0 ? diag : res;
        if (share) step *= 1.0f + float(weight) * 0.5f * ((*share)[i] + (*share)[j]);
        const float nd = cost[i] + step;
        if (nd < cost[j]) {
          cost[j] = nd;
          parent[j] = long(i);
          open.push({nd + h(c + dc, r + dr), j});
        }
      }
  }
  if (!closed[target]) return {};
  std::vector<Eigen::Vector2d> path{g};
  for (long j = long(target); j >= 0; j = parent[size_t(j)]) path.push_back(geo.CellCenter(size_t(j)));
  path.push_back(s);
  std::reverse(path.begin(), path.end());
  if (!checker.IsSegmentValid(path[0], path[1], margin) ||
      !checker.IsSegmentValid(path[path.size() - 2], path.back(), margin))
    return {};
  return path;
}

// Straightens a grid path where that costs no more: from each kept point, the furthest later
// point whose straight segment is valid and costs at most the path it replaces (so the result
// never costs more than the grid path, and a straight segment over floor worn in stays one).
std::vector<Eigen::Vector2d> ShortenByCost(const FootprintChecker& checker, const std::vector<Eigen::Vector2d>& path,
                                           double margin, const std::vector<float>& share, double weight) {
  if (path.size() <= 2) return path;
  const auto& geo = checker.geometry();
  // Cost of the path from point 0 to each point, along the grid path.
  std::vector<double> along(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i)
    along[i] = along[i - 1] + WeightedPathCost({path[i - 1], path[i]}, geo, share, weight);
  std::vector<Eigen::Vector2d> out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t best = i + 1;
    for (size_t j = i + 2; j < path.size(); ++j) {
      if (!checker.IsSegmentValid(path[i], path[j], margin)) break;
      if (WeightedPathCost({path[i], path[j]}, geo, share, weight) <= along[j] - along[i] + 1e-9) best = j;
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

// The nearest point to p (cell centres, ties by index) with the full margin, reachable from p on
// a straight segment valid with the end margin.
std::optional<Eigen::Vector2d> NearestFullMargin(const FootprintChecker& checker, const Eigen::Vector2d& p,
                                                 const TransitPlannerOptions& o, double end_margin) {
  if (checker.IsValid(p, o.margin)) return p;
  if (!checker.IsValidExact(p, end_margin)) return std::nullopt;
  const auto& g = checker.geometry();
  int pc = 0, pr = 0;
  g.CellOf(p.x(), p.y(), &pc, &pr);
  const int k = int(std::ceil(o.end_search_radius / g.resolution));
  struct Cand {
    double d;
    size_t index;
  };
  std::vector<Cand> cands;
  for (int r = pr - k; r <= pr + k; ++r) {
    for (int c = pc - k; c <= pc + k; ++c) {
      if (!g.Contains(c, r)) continue;
      const Eigen::Vector2d q = g.CellCenter(c, r);
      const double d = (q - p).norm();
      if (d <= o.end_search_radius && checker.IsValid(q, o.margin)) cands.push_back({d, g.Index(c, r)});
    }
  }
  std::sort(cands.begin(), cands.end(),
            [](const Cand& a, const Cand& b) { return a.d != b.d ? a.d < b.d : a.index < b.index; });
  for (const Cand& c : cands) {
    const Eigen::Vector2d q = g.CellCenter(c.index);
    if (checker.IsSegmentValidExact(p, q, end_margin)) return q;
  }
  return std::nullopt;
}

void SetXY(ob::ScopedState<ob::RealVectorStateSpace>& s, const Eigen::Vector2d& p) {
  s[0] = p.x();
  s[1] = p.y();
}

}  // namespace

const char* ToString(TransitStatus s) {
  switch (s) {
    case TransitStatus::kExact: return "exact";
    case TransitStatus::kInvalidStart: return "invalid_start";
    case TransitStatus::kInvalidGoal: return "invalid_goal";
    case TransitStatus::kNoSolution: return "no_solution";
    case TransitStatus::kInvalidPath: return "invalid_path";
  }
  return "?";
}

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double l = 0.0;
  for (size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

double WeightedPathCost(const std::vector<Eigen::Vector2d>& path, const occupancy::GridGeometry& geometry,
                        const std::vector<float>& share, double weight) {
  double cost = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const double len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / (0.5 * geometry.resolution))));
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * ((k + 0.5) / n);
      int c = 0, r = 0;
      geometry.CellOf(p.x(), p.y(), &c, &r);
      sum += geometry.Contains(c, r) ? share[geometry.Index(c, r)] : 0.0;
    }
    cost += len * (1.0 + weight * sum / n);
  }
  return cost;
}

TransitPlanner::TransitPlanner(const TransitPlannerOptions& options) : options_(options) {}

TransitResult TransitPlanner::Plan(const FootprintChecker& checker, const Eigen::Vector2d& start,
                                   const Eigen::Vector2d& goal, uint32_t seed, const std::function<bool()>& stop,
                                   const std::vector<float>* repeat_share) const {
  const TransitPlannerOptions& o = options_;
  TransitResult result;
  const auto s = NearestFullMargin(checker, start, o, o.start_margin);
  if (!s) {
    result.status = TransitStatus::kInvalidStart;
    return result;
  }
  const auto g = NearestFullMargin(checker, goal, o, o.end_margin);
  if (!g) {
    result.status = TransitStatus::kInvalidGoal;
    return result;
  }
  std::vector<Eigen::Vector2d> middle;
  if (checker.IsSegmentValid(*s, *g, o.margin)) {
    middle = {*s, *g};
  } else {
    // OMPL writes informational messages to the console; only warnings and errors are wanted.
    // (The log level is process-wide state of OMPL's, harmless and the same for every query.)
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto& geo = checker.geometry();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, geo.origin_x);
    bounds.setHigh(0, geo.x_max());
    bounds.setLow(1, geo.origin_y);
    bounds.setHigh(1, geo.y_max());
    space->setBounds(bounds);
    const uint64_t sampler_seed = seed;
    space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
      return std::make_shared<SeededBoxSampler>(sp, sampler_seed);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const double margin = o.margin;
    si->setStateValidityChecker([&checker, margin](const ob::State* st) {
      const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
      return checker.IsValid({v->values[0], v->values[1]}, margin);
    });
    si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, checker, margin));
    si->setup();
    ob::ScopedState<ob::RealVectorStateSpace> st(space), gl(space);
    SetXY(st, *s);
    SetXY(gl, *g);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(st, gl);
    SeededRRTConnect planner(si, seed);
    planner.setRange(o.range);
    planner.setProblemDefinition(pdef);
    int iterations = 0;
    const int budget = o.max_iterations;
    const ob::PlannerTerminationCondition ptc([&iterations, budget, &stop]() {
      return ++iterations > budget || (stop && stop());
    });
    const ob::PlannerStatus status = planner.solve(ptc);
    result.iterations = std::min(iterations, budget);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      result.status = TransitStatus::kNoSolution;
      return result;
    }
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    SeededSimplifier simplifier(si, seed ^ 0x5bd1e995u);
    auto simplify = [&simplifier](og::PathGeometric& p) {
      simplifier.reduceVertices(p);
      simplifier.shortcutPath(p);
      simplifier.collapseCloseVertices(p);
      simplifier.reduceVertices(p);
    };
    if (o.simplify) simplify(*path);
    if (o.grid_guide) {
      // RRT-Connect's tree finds a way, but often round the far side of a table or through the
      // next room, and shortcuts keep that way (family apartment, perfect localisation, seed 1:
      // the simplified paths were 1.72 x the belief grid's shortest paths in total). The grid's
      // shortest path over the same validity, simplified by OMPL the same way, is taken instead
      // when it is shorter; both pass the same dense check below.
      const std::vector<Eigen::Vector2d> cells = GridPath(checker, *s, *g, o.margin);
      if (cells.size() >= 2) {
        og::PathGeometric guided(si);
        ob::ScopedState<ob::RealVectorStateSpace> p(space);
        for (const Eigen::Vector2d& q : cells) {
          SetXY(p, q);
          guided.append(p.get());
        }
        if (o.simplify) simplify(guided);
        if (guided.length() < path->length()) *path = guided;
      }
    }
    for (size_t i = 0; i < path->getStateCount(); ++i) {
      const auto* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>();
      middle.emplace_back(v->values[0], v->values[1]);
    }
  }
  if (repeat_share && o.repeat_weight > 0.0 && repeat_share->size() == checker.geometry().size()) {
    // There is a way (RRT-Connect found it, or the straight segment is valid): the cheapest one
    // by length and the floor it would sweep a second time replaces it when cheaper.
    const std::vector<Eigen::Vector2d> cells = GridPath(checker, *s, *g, o.margin, repeat_share, o.repeat_weight);
    if (cells.size() >= 2) {
      std::vector<Eigen::Vector2d> weighed = ShortenByCost(checker, cells, o.margin, *repeat_share, o.repeat_weight);
      const auto& geo = checker.geometry();
      if (WeightedPathCost(weighed, geo, *repeat_share, o.repeat_weight) <
          WeightedPathCost(middle, geo, *repeat_share, o.repeat_weight))
        middle = std::move(weighed);
    }
  }
  // start -> s -> ... -> g -> goal, without repeated points.
  std::vector<Eigen::Vector2d> full;
  auto push = [&full](const Eigen::Vector2d& p) {
    if (full.empty() || (full.back() - p).norm() > 1e-9) full.push_back(p);
  };
  push(start);
  for (const auto& p : middle) push(p);
  push(goal);
  // Our own dense check, independent of OMPL's motion validator.
  for (size_t i = 1; i < full.size(); ++i) {
    const bool from_start = i == 1 && !checker.IsValid(start, o.margin);
    const bool to_goal = i + 1 == full.size() && !checker.IsValid(goal, o.margin);
    const bool valid = from_start ? checker.IsSegmentValidExact(full[i - 1], full[i], o.start_margin)
                       : to_goal  ? checker.IsSegmentValidExact(full[i - 1], full[i], o.end_margin)
                                  : checker.IsSegmentValid(full[i - 1], full[i], o.margin);
    if (!valid) {
      result.status = TransitStatus::kInvalidPath;
      return result;
    }
  }
  result.status = TransitStatus::kExact;
  result.path = std::move(full);
  result.length = PathLength(result.path);
  return result;
}

}  // namespace meander::planner
