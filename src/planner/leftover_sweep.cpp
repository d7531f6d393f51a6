#include "meander/planner/leftover_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace meander::planner {
namespace {

using occupancy::CellState;
using occupancy::GridGeometry;

struct Step {
  int dc, dr;
};
constexpr Step kNeighbours[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

}  // namespace

int UncleanedQuarters(const occupancy::PortCoverage& cleaned, const Eigen::Vector2d& centre, double cell) {
  const double q = 0.25 * cell;
  int n = 0;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(-q, -q), Eigen::Vector2d(q, -q), Eigen::Vector2d(-q, q), Eigen::Vector2d(q, q)})
    n += cleaned.PassesAt(centre + d) == 0;
  return n;
}

namespace {

// The sweep's working state on the belief grid.
class SweepGrid {
 public:
  SweepGrid(const occupancy::OccupancyGrid2D& belief, const FootprintChecker& checker,
            const occupancy::PortCoverage& cleaned, const std::vector<Eigen::Vector2d>& abandoned,
            const LeftoverSweepOptions& o)
      : g_(belief.geometry), station_(g_.size(), 0), remaining_(g_.size(), 0), cost_(g_.size(), kInf),
        parent_(g_.size(), -1) {
    const double need = checker.radius() + o.margin;
    const double diag = std::sqrt(2.0) * g_.resolution;
    std::vector<uint8_t> excluded(g_.size(), 0);
    const int x = int(std::ceil(o.exclusion_radius / g_.resolution));
    for (const Eigen::Vector2d& a : abandoned) {
      int ac = 0, ar = 0;
      g_.CellOf(a.x(), a.y(), &ac, &ar);
      for (int r = ar - x; r <= ar + x; ++r)
        for (int c = ac - x; c <= ac + x; ++c)
          if (g_.Contains(c, r) && (g_.CellCenter(c, r) - a).norm() <= o.exclusion_radius + 1e-9)
            excluded[g_.Index(c, r)] = 1;
    }
    for (size_t i = 0; i < g_.size(); ++i) {
      if (belief.cells[i] != CellState::kFree) continue;
      const Eigen::Vector2d p = g_.CellCenter(i);
      remaining_[i] = excluded[i] ? 0 : uint8_t(UncleanedQuarters(cleaned, p, g_.resolution));
      // The checker's bound is a cell diagonal short (a point anywhere in its cell); at a cell
      // centre the exact test lets the body come a few centimetres closer to walls.
      const double clearance = checker.Clearance(p);
      station_[i] = clearance >= need || (clearance >= need - diag && checker.IsValidExact(p, o.margin));
    }
    const int k = int(std::ceil(o.reach / g_.resolution));
    for (int dr = -k; dr <= k; ++dr)
      for (int dc = -k; dc <= k; ++dc)
        if (std::hypot(dc, dr) * g_.resolution <= o.reach + 1e-9) disk_.push_back({dc, dr});
    // Edge targets (beside a wall or furniture the beams saw) count from further off: the
    // sweep's follower pulls the body toward such walls by up to edge_reach.
    edge_.assign(g_.size(), 0);
    const int e = int(std::ceil(o.edge_band / g_.resolution));
    for (int r = 0; r < g_.height; ++r)
      for (int c = 0; c < g_.width; ++c) {
        if (!remaining_[g_.Index(c, r)]) continue;
        for (int dr = -e; dr <= e && !edge_[g_.Index(c, r)]; ++dr)
          for (int dc = -e; dc <= e; ++dc)
            if (g_.Contains(c + dc, r + dr) && belief.cells[g_.Index(c + dc, r + dr)] == CellState::kOccupied) {
              edge_[g_.Index(c, r)] = 1;
              break;
            }
      }
    const int k2 = int(std::ceil((o.reach + o.edge_reach) / g_.resolution));
    for (int dr = -k2; dr <= k2; ++dr)
      for (int dc = -k2; dc <= k2; ++dc) {
        const double d = std::hypot(dc, dr) * g_.resolution;
        if (d > o.reach + 1e-9 && d <= o.reach + o.edge_reach + 1e-9) ring_.push_back({dc, dr});
      }
  }

  const GridGeometry& geometry() const { return g_; }
  bool IsStation(int c, int r) const { return g_.Contains(c, r) && station_[g_.Index(c, r)]; }

  // Target floor the station at (c, r) would clean, in quarter cells.
  int Gain(int c, int r) const {
    int n = 0;
    for (const Step& s : disk_) {
      const int cc = c + s.dc, rr = r + s.dr;
      if (g_.Contains(cc, rr)) n += remaining_[g_.Index(cc, rr)];
    }
    for (const Step& s : ring_) {
      const int cc = c + s.dc, rr = r + s.dr;
      if (g_.Contains(cc, rr) && edge_[g_.Index(cc, rr)]) n += remaining_[g_.Index(cc, rr)];
    }
    return n;
  }
  // Cleans the disk around (c, r); the target quarter cells it took.
  int Cover(int c, int r) {
    int n = 0;
    for (const Step& s : disk_) {
      const int cc = c + s.dc, rr = r + s.dr;
      if (!g_.Contains(cc, rr)) continue;
      uint8_t& t = remaining_[g_.Index(cc, rr)];
      if (t) taken_.push_back(g_.Index(cc, rr));
      n += t;
      t = 0;
    }
    for (const Step& s : ring_) {
      const int cc = c + s.dc, rr = r + s.dr;
      if (!g_.Contains(cc, rr) || !edge_[g_.Index(cc, rr)]) continue;
      uint8_t& t = remaining_[g_.Index(cc, rr)];
      if (t) taken_.push_back(g_.Index(cc, rr));
      n += t;
      t = 0;
    }
    return n;
  }

  // A step from (c, r) by s stays on stations (a diagonal one needs both side cells).
  bool CanStep(int c, int r, const Step& s) const {
    if (!IsStation(c + s.dc, r + s.dr)) return false;
    return !(s.dc && s.dr) || (IsStation(c + s.dc, r) && IsStation(c, r + s.dr));
  }

  // Dijkstra over stations from the seeds (cell index, initial cost) to the nearest station that
  // cleans at least min_gain cells, up to max_cost [m]. The cells of the path, seed first, and its
  // cost; empty when there is none.
  std::vector<size_t> NearestWorthwhile(const std::vector<std::pair<size_t, float>>& seeds, int min_gain,
                                        double max_cost, double* cost_out) {
    using Item = std::pair<float, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    for (size_t i : touched_) {
      cost_[i] = kInf;
      parent_[i] = -1;
    }
    touched_.clear();
    for (const auto& [i, d] : seeds) {
      if (d < cost_[i]) {
        cost_[i] = d;
        touched_.push_back(i);
        open.push({d, i});
      }
    }
    const float res = float(g_.resolution), diag = float(std::sqrt(2.0) * g_.resolution);
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (d > cost_[i]) continue;
      if (d > max_cost) break;
      const int c = int(i % size_t(g_.width)), r = int(i / size_t(g_.width));
      if (Gain(c, r) >= min_gain) {
        std::vector<size_t> path;
        for (long j = long(i); j >= 0; j = parent_[size_t(j)]) path.push_back(size_t(j));
        std::reverse(path.begin(), path.end());
        *cost_out = d;
        return path;
      }
      for (const Step& s : kNeighbours) {
        if (!CanStep(c, r, s)) continue;
        const size_t j = g_.Index(c + s.dc, r + s.dr);
        const float nd = d + (s.dc && s.dr ? diag : res);
        if (nd < cost_[j]) {
          if (cost_[j] == kInf) touched_.push_back(j);
          cost_[j] = nd;
          parent_[j] = long(i);
          open.push({nd, j});
        }
      }
    }
    return {};
  }

 private:
  static constexpr float kInf = std::numeric_limits<float>::infinity();
  GridGeometry g_;
  std::vector<uint8_t> station_, edge_;
  std::vector<uint8_t> remaining_;  // uncleaned quarters (0-4) of each target cell
  std::vector<Step> disk_, ring_;  // within reach; beyond it, within reach + edge_reach (edge targets)
  std::vector<float> cost_;
  std::vector<long> parent_;
  std::vector<size_t> touched_;
  std::vector<size_t> taken_;  // target cells covered since the last TakeCovered, in order

 public:
  // The target cells covered since the last call, in order; starts afresh.
  std::vector<size_t> TakeCovered() { return std::exchange(taken_, {}); }
};

// Drops the points between collinear steps: the follower gets corners, not 5 cm hops.
std::vector<Eigen::Vector2d> Corners(const std::vector<Eigen::Vector2d>& pts) {
  if (pts.size() < 3) return pts;
  std::vector<Eigen::Vector2d> out{pts.front()};
  for (size_t k = 1; k + 1 < pts.size(); ++k) {
    const Eigen::Vector2d a = pts[k] - pts[k - 1], b = pts[k + 1] - pts[k];
    if (std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-9 || a.dot(b) < 0) out.push_back(pts[k]);
  }
  out.push_back(pts.back());
  return out;
}

// The greedy walk from station `start_cell`: the station centres and the target cells cleaned.
std::vector<Eigen::Vector2d> Walk(SweepGrid& grid, size_t start_cell, const LeftoverSweepOptions& o,
                                  size_t* covered, double* length) {
  const GridGeometry& g = grid.geometry();
  int c = int(start_cell % size_t(g.width)), r = int(start_cell / size_t(g.width));
  std::vector<Eigen::Vector2d> pts{g.CellCenter(c, r)};
  *covered = size_t(grid.Cover(c, r));
  *length = 0.0;
  Step heading{0, 0};
  while (*length < o.max_length) {
    // The neighbour that cleans the most; straight on when it cleans nearly as much (fewer turns).
    int best = -1, best_gain = 0, straight_gain = -1;
    for (int n = 0; n < 8; ++n) {
      const Step& s = kNeighbours[n];
      if (!grid.CanStep(c, r, s)) continue;
      const int gain = grid.Gain(c + s.dc, r + s.dr);
      if (s.dc == heading.dc && s.dr == heading.dr) straight_gain = gain;
      if (gain > best_gain) {
        best_gain = gain;
        best = n;
      }
    }
    if (best >= 0) {
      Step s = kNeighbours[best];
      if (straight_gain > 0 && 5 * straight_gain >= 4 * best_gain) s = heading;
      c += s.dc;
      r += s.dr;
      heading = s;
      *length += std::hypot(s.dc, s.dr) * g.resolution;
      pts.push_back(g.CellCenter(c, r));
      *covered += size_t(grid.Cover(c, r));
      continue;
    }
    // Nothing next to the body: drive (along stations) to the nearest place worth cleaning.
    double cost = 0.0;
    const std::vector<size_t> hop =
        grid.NearestWorthwhile({{g.Index(c, r), 0.0f}}, 4 * o.min_station_cells, o.max_approach, &cost);
    if (hop.size() < 2) break;
    for (size_t h = 1; h < hop.size(); ++h) {
      const int hc = int(hop[h] % size_t(g.width)), hr = int(hop[h] / size_t(g.width));
      heading = {hc - c, hr - r};
      c = hc;
      r = hr;
      pts.push_back(g.CellCenter(c, r));
      *covered += size_t(grid.Cover(c, r));
    }
    *length += cost;
  }
  return pts;
}

}  // namespace

SweepPlan PlanLeftoverSweep(const occupancy::OccupancyGrid2D& belief, const FootprintChecker& checker,
                            const occupancy::PortCoverage& cleaned, const Eigen::Vector2d& from,
                            const std::vector<Eigen::Vector2d>& abandoned, const LeftoverSweepOptions& o) {
  SweepPlan plan;
  plan.approach_m = std::numeric_limits<double>::infinity();
  SweepGrid grid(belief, checker, cleaned, abandoned, o);
  const GridGeometry& g = grid.geometry();
  // Seeds: stations within 0.3 m of where the robot believes it is (it may stand closer to an
  // obstacle than a station may), each at its straight-line distance; further (up to
  // seed_radius) when there is none that near.
  std::vector<std::pair<size_t, float>> seeds;
  int fc = 0, fr = 0;
  g.CellOf(from.x(), from.y(), &fc, &fr);
  for (double radius = 0.3; seeds.empty() && radius <= o.seed_radius + 1e-9; radius += 0.3) {
    const int k = int(std::ceil(radius / g.resolution));
    for (int r = fr - k; r <= fr + k; ++r)
      for (int c = fc - k; c <= fc + k; ++c) {
        if (!grid.IsStation(c, r)) continue;
        const double d = (g.CellCenter(c, r) - from).norm();
        if (d <= radius) seeds.push_back({g.Index(c, r), float(d)});
      }
  }
  // None near (the body stands among chair legs, closer to them than a station may): the
  // nearest worthwhile station anywhere, reached by a transit (below), is the plan; the caller
  // first backs out of where it stands (SweepPlan::from_near_station).
  plan.from_near_station = !seeds.empty();
  // The nearest place worth cleaning; when the walk from there cleans too little (a few cells
  // in a corner), its targets are spent and the next nearest is tried.
  for (int attempt = 0; attempt < o.max_starts; ++attempt) {
    double approach = 0.0;
    std::vector<size_t> first =
        grid.NearestWorthwhile(seeds, 4 * o.min_station_cells, std::numeric_limits<double>::infinity(), &approach);
    bool elsewhere = false;
    if (first.empty()) {
      // Nothing left where stations lead (a door too tight for a station's margin, say): the
      // nearest worthwhile station anywhere, reached by a transit (OMPL with its own margins).
      double best = std::numeric_limits<double>::infinity();
      for (int r = 0; r < g.height; ++r)
        for (int c = 0; c < g.width; ++c) {
          if (!grid.IsStation(c, r)) continue;
          const double d = (g.CellCenter(c, r) - from).norm();
          if (d < best && grid.Gain(c, r) >= 4 * o.min_station_cells) {
            best = d;
            first = {g.Index(c, r)};
          }
        }
      if (first.empty()) return plan;
      approach = std::max(best, o.max_approach + 1e-3);
      elsewhere = true;
    }
    size_t covered = 0;
    double length = 0.0;
    grid.TakeCovered();  // what earlier, too small walks took stays taken, but is not this plan's
    std::vector<Eigen::Vector2d> pts = Walk(grid, first.back(), o, &covered, &length);
    const double gain = double(covered) * 0.25 * g.cell_area();
    if (gain < o.min_gain) continue;
    std::vector<Eigen::Vector2d> approach_pts;
    if (!elsewhere)
      for (size_t i : first) approach_pts.push_back(g.CellCenter(i));
    plan.path = Corners(pts);
    plan.approach = Corners(approach_pts);
    plan.approach_m = approach;
    plan.gain_m2 = gain;
    plan.length_m = length;
    for (size_t i : grid.TakeCovered()) plan.targets.push_back(g.CellCenter(i));
    return plan;
  }
  return plan;
}

}  // namespace meander::planner
