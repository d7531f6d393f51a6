#include "meander/eval/ideal_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "meander/core/angles.hpp"
#include "meander/eval/wall_axis.hpp"
#include "meander/occupancy/summed_area.hpp"
#include "meander/planner/mode_tour.hpp"

namespace meander::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kNone = std::numeric_limits<size_t>::max();

// Ways over the collision-free centres (8-connected, no corner cutting), a metre costing
// 1 + weight x the share of the port's square around it cleaned exactly once.
class WayFinder {
 public:
  WayFinder(const occupancy::GridGeometry& g, const std::vector<uint8_t>& free, double port_width, double weight)
      : g_(g), free_(free), half_(std::max(0, int(std::lround(0.5 * port_width / g.resolution)))), weight_(weight),
        dist_(g.size(), kInf), parent_(g.size(), kNone), cost_(g.size(), 1.0) {}

  // The per-cell cost from the passes so far (call before each search that should see them).
  void Update(const occupancy::PortCoverage& cleaned) {
    if (weight_ <= 0.0) return;
    const std::vector<uint16_t>& passes = cleaned.passes();
    const occupancy::SummedArea once(g_, [&](int c, int r) { return passes[g_.Index(c, r)] == 1; });
    for (int r = 0; r < g_.height; ++r) {
      for (int c = 0; c < g_.width; ++c) {
        const int c0 = std::max(0, c - half_), c1 = std::min(g_.width, c + half_ + 1);
        const int r0 = std::max(0, r - half_), r1 = std::min(g_.height, r + half_ + 1);
        const double share = double(once.Count(c0, r0, c1, r1)) / double((c1 - c0) * (r1 - r0));
        cost_[g_.Index(c, r)] = 1.0 + weight_ * share;
      }
    }
  }

  // Dijkstra from `from`; stops early once `target` is settled (kNone: the whole floor).
  void Search(size_t from, size_t target = kNone) {
    std::fill(dist_.begin(), dist_.end(), kInf);
    std::fill(parent_.begin(), parent_.end(), kNone);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist_[from] = 0.0;
    open.push({0.0, from});
    const double h = g_.resolution;
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (d > dist_[i]) continue;
      if (i == target) break;
      const int c = int(i % size_t(g_.width)), r = int(i / size_t(g_.width));
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (!dc && !dr) continue;
          const int nc = c + dc, nr = r + dr;
          if (!Free(nc, nr)) continue;
          if (dc && dr && (!Free(c + dc, r) || !Free(c, r + dr))) continue;
          const size_t j = g_.Index(nc, nr);
          const double len = (dc && dr) ? h * std::sqrt(2.0) : h;
          const double nd = d + len * 0.5 * (cost_[i] + cost_[j]);
          if (nd < dist_[j]) {
            dist_[j] = nd;
            parent_[j] = i;
            open.push({nd, j});
          }
        }
      }
    }
  }

  double Dist(size_t i) const { return dist_[i]; }

  // Waypoints from `start` (the search's origin, at position p0) to cell `goal`: the cells back
  // along the search tree, pulled straight wherever the straight stretch is free and no dearer.
  std::vector<Eigen::Vector2d> Way(const Eigen::Vector2d& p0, size_t goal) const {
    std::vector<size_t> cells;
    for (size_t i = goal; i != kNone; i = parent_[i]) cells.push_back(i);
    std::reverse(cells.begin(), cells.end());
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(cells.size());
    for (size_t i : cells) pts.push_back(g_.CellCenter(i));
    if (!pts.empty()) pts.front() = p0;
    std::vector<Eigen::Vector2d> way;
    size_t anchor = 0;
    while (anchor + 1 < pts.size()) {
      size_t next = anchor + 1;
      for (size_t k = anchor + 2; k < pts.size(); ++k) {
        const double along = dist_[cells[k]] - dist_[cells[anchor]];
        if (!Straight(pts[anchor], pts[k], along + 1e-9)) break;
        next = k;
      }
      way.push_back(pts[next]);
      anchor = next;
    }
    return way;
  }

  // True when the straight stretch a-b runs over free centres and costs at most max_cost.
  bool Straight(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double max_cost = kInf) const {
    const double len = (b - a).norm();
    const int n = std::max(1, int(std::ceil(len / (0.5 * g_.resolution))));
    double cost = 0.0;
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d p = a + (b - a) * (double(s) / n);
      int c = 0, r = 0;
      g_.CellOf(p.x(), p.y(), &c, &r);
      if (!Free(c, r)) return false;
      if (s > 0) cost += len / n * cost_[g_.Index(c, r)];
      if (cost > max_cost) return false;
    }
    return true;
  }

  // The free cell nearest to p within radius [m], kNone if none.
  size_t NearestFree(const Eigen::Vector2d& p, double radius) const {
    int c0 = 0, r0 = 0;
    g_.CellOf(p.x(), p.y(), &c0, &r0);
    const int k = int(std::ceil(radius / g_.resolution));
    size_t best = kNone;
    double best_d = kInf;
    for (int r = r0 - k; r <= r0 + k; ++r) {
      for (int c = c0 - k; c <= c0 + k; ++c) {
        if (!Free(c, r)) continue;
        const double d = (g_.CellCenter(c, r) - p).squaredNorm();
        if (d < best_d) best_d = d, best = g_.Index(c, r);
      }
    }
    return best_d <= radius * radius ? best : kNone;
  }

  size_t CellAt(const Eigen::Vector2d& p) const {
    int c = 0, r = 0;
    g_.CellOf(p.x(), p.y(), &c, &r);
    return Free(c, r) ? g_.Index(c, r) : NearestFree(p, 2.0 * g_.resolution);
  }

 private:
  bool Free(int c, int r) const { return g_.Contains(c, r) && free_[g_.Index(c, r)] != 0; }

  const occupancy::GridGeometry& g_;
  const std::vector<uint8_t>& free_;
  int half_;
  double weight_;
  std::vector<double> dist_;
  std::vector<size_t> parent_;
  std::vector<double> cost_;
};

// The true path as it is driven: turns on the spot, straight stretches, every pose swept by the
// port and kept in the current owner's stretch.
class Driver {
 public:
  Driver(const IdealCoverageOptions& o, occupancy::PortCoverage& cleaned, std::vector<PathStretch>& path,
         const Pose2& start)
      : o_(o), cleaned_(cleaned), path_(path), pose_(start) {
    cleaned_.AddPose(pose_);
  }

  void SetOwner(int part) {
    if (!path_.empty() && path_.back().part == part) return;
    path_.push_back({part, {pose_}});
  }

  void TurnTo(double heading) {
    const double delta = WrapAngle(heading - pose_.theta);
    const int n = int(std::ceil(std::abs(delta) / DegToRad(o_.turn_step_deg) - 1e-9));
    const double start = pose_.theta;
    for (int s = 1; s <= n; ++s) Add(Pose2(pose_.x, pose_.y, WrapAngle(start + delta * s / n)));
    turn_ += std::abs(delta);
  }

  void DriveTo(const Eigen::Vector2d& p) {
    const Eigen::Vector2d from = pose_.position(), v = p - from;
    const double len = v.norm();
    if (len < 1e-9) return;
    TurnTo(std::atan2(v.y(), v.x()));
    const int n = int(std::ceil(len / o_.step - 1e-9));
    const double heading = pose_.theta;
    for (int s = 1; s <= n; ++s) {
      const Eigen::Vector2d q = from + v * (double(s) / n);
      Add(Pose2(q.x(), q.y(), heading));
    }
    length_ += len;
    if (!path_.empty() && path_.back().part == kTransitStretch) transit_ += len;
  }

  // Half a circle round `pivot` from the current position to the point opposite, bulging along
  // the current heading (a U-turn whose port's inner end stays at the pivot).
  void HalfCircle(const Eigen::Vector2d& pivot) {
    const Eigen::Vector2d r0 = pose_.position() - pivot;
    const double radius = r0.norm();
    if (radius < 1e-9) return;
    const Eigen::Vector2d h(std::cos(pose_.theta), std::sin(pose_.theta)), left(-r0.y(), r0.x());
    const double sign = left.dot(h) >= 0.0 ? 1.0 : -1.0;
    const int n = std::max(2, int(std::ceil(kPi * radius / o_.step)));
    const double theta0 = pose_.theta;
    for (int s = 1; s <= n; ++s) {
      const double phi = sign * kPi * s / n;
      const Eigen::Vector2d q = pivot + Eigen::Vector2d(std::cos(phi) * r0.x() - std::sin(phi) * r0.y(),
                                                        std::sin(phi) * r0.x() + std::cos(phi) * r0.y());
      Add(Pose2(q.x(), q.y(), WrapAngle(theta0 + phi)));
    }
    length_ += kPi * radius;
    turn_ += kPi;
  }

  const Pose2& pose() const { return pose_; }
  double length() const { return length_; }
  double transit() const { return transit_; }
  double turn() const { return turn_; }

 private:
  void Add(const Pose2& p) {
    pose_ = p;
    cleaned_.AddPose(p);
    if (!path_.empty()) path_.back().poses.push_back(p);
  }

  const IdealCoverageOptions& o_;
  occupancy::PortCoverage& cleaned_;
  std::vector<PathStretch>& path_;
  Pose2 pose_;
  double length_ = 0.0, transit_ = 0.0, turn_ = 0.0;
};

using LaneSequence = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;

// The lanes of a cell in the order and direction they are driven when it is entered at corner
// `mode` (bit 0: from its last lane, bit 1: against the sweep direction): across the cell, each
// lane from its end nearer to where the last one ended.
LaneSequence CellLanes(const planner::BoustrophedonCell& c, int mode) {
  const bool reverse = mode & 1, flip = mode & 2;
  const size_t m = c.lanes.size();
  LaneSequence seq;
  for (size_t idx = 0; idx < m; ++idx) {
    const planner::SweepLane& lane = c.lanes[reverse ? m - 1 - idx : idx];
    std::pair<Eigen::Vector2d, Eigen::Vector2d> ab = flip ? std::pair{lane.b, lane.a} : std::pair{lane.a, lane.b};
    if (idx > 0 && (ab.second - seq.back().second).norm() < (ab.first - seq.back().second).norm())
      std::swap(ab.first, ab.second);
    seq.push_back(ab);
  }
  return seq;
}

// Half-circle switches (IdealCoverageOptions::lane_switch): where the next lane starts right
// beside this one's end, both are cut short by half a lane distance and joined by a half circle
// round the point between them, if it fits the floor. The pivots, per lane (after it).
std::vector<std::optional<Eigen::Vector2d>> HalfCircles(LaneSequence& seq, double d, double tol, const WayFinder& ways) {
  std::vector<std::optional<Eigen::Vector2d>> pivot(seq.size());
  for (size_t i = 0; i + 1 < seq.size(); ++i) {
    const auto& [a, b] = seq[i];
    const Eigen::Vector2d a2 = seq[i + 1].first;
    const double len = (b - a).norm(), len2 = (seq[i + 1].second - a2).norm();
    if (len < 0.5 * d + tol || len2 < 0.5 * d + tol) continue;
    const Eigen::Vector2d u = (b - a) / len, across = a2 - b;
    if (std::abs(across.norm() - d) > tol || std::abs(across.dot(u)) > tol) continue;
    const Eigen::Vector2d b2 = b - 0.5 * d * u, start2 = a2 - 0.5 * d * u, p = 0.5 * (b2 + start2);
    if (i > 0 && pivot[i - 1] && (b2 - seq[i].first).dot(u) < tol) continue;  // cut at both ends to nothing
    bool fits = true;
    for (int k = 0; k <= 16 && fits; ++k) {
      const double phi = kPi * k / 16;
      const Eigen::Vector2d q = p - 0.5 * across * std::cos(phi) + 0.5 * d * u * std::sin(phi);
      fits = ways.Straight(q, q);
    }
    if (!fits) continue;
    seq[i].second = b2;
    seq[i + 1].first = start2;
    pivot[i] = p;
  }
  return pivot;
}

struct CellTour {
  std::vector<std::pair<size_t, int>> steps;  // (cell, entry corner)
  double length_m = 0.0, greedy_length_m = 0.0;
};

// The tour over the cells with lanes (planner/mode_tour) on shortest ways, dock to dock, before
// anything is cleaned. Cells the dock has no way to are left out. progress(0..1) per search.
CellTour PlanCellTour(WayFinder& ways, const std::vector<planner::BoustrophedonCell>& cells,
                      const Eigen::Vector2d& dock, const std::function<void(double)>& progress) {
  std::vector<size_t> items;
  for (size_t c = 0; c < cells.size(); ++c)
    if (!cells[c].lanes.empty()) items.push_back(c);
  const size_t n = items.size(), states = 4 * n;
  std::vector<size_t> entry_cell(states), exit_cell(states);
  for (size_t i = 0; i < n; ++i) {
    for (int m = 0; m < 4; ++m) {
      const LaneSequence seq = CellLanes(cells[items[i]], m);
      entry_cell[i * 4 + size_t(m)] = ways.CellAt(seq.front().first);
      exit_cell[i * 4 + size_t(m)] = ways.CellAt(seq.back().second);
    }
  }
  // dist[e][x]: from exit state e (then the dock, row `states`) to entry state x; home[e] from
  // exit state e to the dock (ways are symmetric: the search from the dock gives both).
  std::vector<std::vector<double>> dist(states + 1, std::vector<double>(states, kInf));
  std::vector<double> home(states, kInf);
  auto fill = [&](size_t row, size_t from) {
    if (from == kNone) return;
    ways.Search(from);
    for (size_t x = 0; x < states; ++x)
      if (entry_cell[x] != kNone) dist[row][x] = ways.Dist(entry_cell[x]);
    if (row == states)
      for (size_t x = 0; x < states; ++x)
        if (exit_cell[x] != kNone) home[x] = ways.Dist(exit_cell[x]);
  };
  fill(states, ways.CellAt(dock));
  for (size_t e = 0; e < states; ++e) {
    // Exits of one cell often share a corner: search each corner once.
    size_t same = e;
    for (size_t f = e - e % 4; f < e; ++f)
      if (exit_cell[f] == exit_cell[e]) same = f;
    if (same != e) dist[e] = dist[same];
    else fill(e, exit_cell[e]);
    if (progress) progress(double(e + 1) / double(states));
  }
  std::vector<size_t> reach;
  for (size_t i = 0; i < n; ++i) {
    bool any = false;
    for (int m = 0; m < 4; ++m) any = any || dist[states][i * 4 + size_t(m)] < kInf;
    if (any) reach.push_back(i);
  }
  constexpr double kUnreachable = 1e9;  // [m] between cells no way joins: keeps the sums finite
  auto finite = [](double v) { return v < kInf ? v : kUnreachable; };
  planner::ModeTourProblem problem;
  problem.items = int(reach.size());
  problem.modes = 4;
  problem.start_cost = [&](int i, int m) { return finite(dist[states][reach[size_t(i)] * 4 + size_t(m)]); };
  problem.cost = [&](int i, int mi, int j, int mj) {
    return finite(dist[reach[size_t(i)] * 4 + size_t(mi)][reach[size_t(j)] * 4 + size_t(mj)]);
  };
  problem.end_cost = [&](int i, int m) { return finite(home[reach[size_t(i)] * 4 + size_t(m)]); };
  const planner::ModeTour tour = planner::SolveModeTour(problem);
  CellTour out;
  out.length_m = tour.cost;
  out.greedy_length_m = tour.greedy_cost;
  for (const planner::ModeTourStep& st : tour.steps) out.steps.push_back({items[reach[size_t(st.item)]], st.mode});
  return out;
}

IdealCoverageRun RunOnce(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& coverage,
                         const IdealCoverageOptions& o, double direction, const std::function<void(double)>& progress) {
  IdealCoverageRun run;
  run.floor = ComputeCleanableFloor(plan, dock, coverage);
  run.direction = direction;
  const occupancy::GridGeometry& g = run.floor.geometry;
  run.cleaned = std::make_unique<occupancy::PortCoverage>(g, coverage.port_width);
  const std::vector<planner::BoustrophedonCell> cells =
      planner::DecomposeBoustrophedon(g, run.floor.centre_reachable, direction, o.cells);
  run.cells = int(cells.size());
  for (const auto& c : cells) run.lanes += int(c.lanes.size());

  WayFinder ways(g, run.floor.centre_reachable, coverage.port_width, o.transit_repeat_weight);
  Driver drive(o, *run.cleaned, run.path, dock);
  // Along a way found from the current pose; false when there is none.
  auto go = [&](const Eigen::Vector2d& to) {
    if (ways.Straight(drive.pose().position(), to)) {
      drive.DriveTo(to);
      return true;
    }
    const size_t from = ways.CellAt(drive.pose().position()), goal = ways.CellAt(to);
    if (from == kNone || goal == kNone) return false;
    ways.Update(*run.cleaned);
    ways.Search(from, goal);
    if (ways.Dist(goal) == kInf) return false;
    for (const Eigen::Vector2d& p : ways.Way(drive.pose().position(), goal)) drive.DriveTo(p);
    drive.DriveTo(to);
    return true;
  };
  auto clean_cell = [&](size_t c, int mode) {
    LaneSequence seq = CellLanes(cells[c], mode);
    std::vector<std::optional<Eigen::Vector2d>> pivot(seq.size());
    if (o.lane_switch == "half_circle") pivot = HalfCircles(seq, o.cells.lane_distance, 0.5 * g.resolution, ways);
    drive.SetOwner(kTransitStretch);
    go(seq.front().first);
    drive.SetOwner(int(c));
    for (size_t i = 0; i < seq.size(); ++i) {
      const auto& [a, b] = seq[i];
      if (!(i > 0 && pivot[i - 1]) && !go(a)) break;
      drive.DriveTo(b);
      run.lane_length_m += (b - a).norm();
      if (pivot[i]) drive.HalfCircle(*pivot[i]);
    }
  };

  size_t total = 0;
  for (const auto& c : cells) total += !c.lanes.empty();
  size_t done_count = 0;
  if (o.tour_cells > 0 && total <= size_t(o.tour_cells)) {
    const CellTour tour = PlanCellTour(ways, cells, dock.position(), [&](double share) {
      if (progress) progress(0.5 * share);
    });
    run.tour_length_m = tour.length_m;
    run.greedy_tour_length_m = tour.greedy_length_m;
    for (const auto& [c, mode] : tour.steps) {
      clean_cell(c, mode);
      ++done_count;
      if (progress) progress(0.5 + 0.5 * double(done_count) / double(total));
    }
  } else {
    // Nearest first: from where the last cell ended, the cell whose corner is cheapest to reach.
    std::vector<uint8_t> done(cells.size(), 0);
    for (size_t c = 0; c < cells.size(); ++c) done[c] = cells[c].lanes.empty();
    while (done_count < total) {
      const size_t from = ways.CellAt(drive.pose().position());
      if (from == kNone) break;
      ways.Update(*run.cleaned);
      ways.Search(from);
      double best = kInf;
      size_t best_cell = kNone;
      int best_entry = 0;
      for (size_t c = 0; c < cells.size(); ++c) {
        if (done[c]) continue;
        for (int e = 0; e < 4; ++e) {
          const size_t at = ways.CellAt(CellLanes(cells[c], e).front().first);
          const double d = at == kNone ? kInf : ways.Dist(at);
          if (d < best) best = d, best_cell = c, best_entry = e;
        }
      }
      if (best_cell == kNone) break;
      clean_cell(best_cell, best_entry);
      done[best_cell] = 1;
      ++done_count;
      if (progress) progress(double(done_count) / double(total));
    }
  }
  run.cells_unreached = int(total - done_count);
  drive.SetOwner(kTransitStretch);
  go(dock.position());
  drive.TurnTo(dock.theta);

  run.report = EvaluateCoverage(run.floor, *run.cleaned);
  run.repeat_causes = AttributeRepeats(run.floor, *run.cleaned, run.path, coverage.port_width);
  run.path_length_m = drive.length();
  run.transit_length_m = drive.transit();
  run.turn_angle_rad = drive.turn();
  run.time_s = run.path_length_m / o.speed + run.turn_angle_rad / o.turn_rate;
  return run;
}

}  // namespace

IdealCoverageRun RunIdealCoverage(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& coverage,
                                  const IdealCoverageOptions& o, const std::function<void(double)>& progress) {
  if (o.direction_deg >= 0.0) return RunOnce(plan, dock, coverage, o, DegToRad(o.direction_deg), progress);
  const occupancy::GridGeometry g = ToOccupancyGeometry(plan.grid);
  std::vector<uint8_t> blocked(g.size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = plan.BlocksBelow(i, coverage.robot_height);
  const double axis = DominantWallDirection(g, blocked).value_or(0.0);
  auto half = [&](double offset) {
    return [&progress, offset](double share) {
      if (progress) progress(offset + 0.5 * share);
    };
  };
  IdealCoverageRun along = RunOnce(plan, dock, coverage, o, axis, half(0.0));
  IdealCoverageRun across = RunOnce(plan, dock, coverage, o, axis + 0.5 * kPi, half(0.5));
  // The fewer repeats wins (the yardstick is for repeated coverage), then the shorter path.
  const bool take_across = across.report.repeated < along.report.repeated - 1e-9 ||
                           (std::abs(across.report.repeated - along.report.repeated) <= 1e-9 &&
                            across.path_length_m < along.path_length_m);
  return take_across ? std::move(across) : std::move(along);
}

}  // namespace meander::eval
