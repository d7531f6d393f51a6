#include "meander/planner/part_candidate_generator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;

Eigen::Vector2d Left(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

// Clearance from OCCUPIED cells only: where a predicted lane may run (unknown space is allowed
// there — the real part will sense it — but never through a seen obstacle).
class PermissiveClearance {
 public:
  explicit PermissiveClearance(const occupancy::OccupancyGrid2D& belief) : g_(belief.geometry) {
    std::vector<uint8_t> occ(belief.cells.size());
    for (size_t i = 0; i < occ.size(); ++i) occ[i] = belief.cells[i] == CellState::kOccupied;
    d_ = occupancy::DistanceToMask(g_, occ);
    const double diag = std::sqrt(2.0) * g_.resolution;
    for (int r = 0; r < g_.height; ++r)
      for (int c = 0; c < g_.width; ++c) {
        const double to_edge = g_.resolution * (0.5 + std::min({c, r, g_.width - 1 - c, g_.height - 1 - r}));
        float& v = d_[g_.Index(c, r)];
        v = float(std::max(0.0, std::min(double(v), to_edge) - diag));
      }
  }
  double At(const Eigen::Vector2d& p) const {
    int c = 0, r = 0;
    g_.CellOf(p.x(), p.y(), &c, &r);
    return g_.Contains(c, r) ? d_[g_.Index(c, r)] : 0.0;
  }

 private:
  occupancy::GridGeometry g_;
  std::vector<float> d_;
};

struct BorderGroup {
  BorderKind kind;
  Eigen::Vector2d outward;
  std::vector<PlannerNode> nodes;
  std::optional<int> lane_id;
};

}  // namespace

const char* ToString(BorderKind k) {
  switch (k) {
    case BorderKind::kBeyondLastLane: return "beyond_last_lane";
    case BorderKind::kBeforeFirstLane: return "before_first_lane";
    case BorderKind::kLaneStarts: return "lane_starts";
    case BorderKind::kLaneEnds: return "lane_ends";
  }
  return "?";
}

PartCandidateGenerator::PartCandidateGenerator(const PartCandidateOptions& options) : options_(options) {}

std::vector<PartCandidate> PartCandidateGenerator::Generate(const PlanningView& view) const {
  assert(view.belief && view.checker && view.cleaned);
  const PartCandidateOptions& o = options_;
  const occupancy::OccupancyGrid2D& belief = *view.belief;
  const FootprintChecker& checker = *view.checker;
  const occupancy::GridGeometry& g = belief.geometry;
  const double radius = checker.radius();
  const PermissiveClearance permissive(belief);
  auto may_drive = [&](const Eigen::Vector2d& p) { return permissive.At(p) >= radius + o.lane_margin; };
  const double step = 0.5 * g.resolution;

  std::vector<PartCandidate> out;
  for (const PlannerPart& part : view.parts) {
    // The part's lane axis from the first lane with two nodes; the side its lanes step toward.
    const PlannerLane* axis_lane = nullptr;
    for (const auto& l : part.lanes)
      if (l.nodes.size() >= 2) {
        axis_lane = &l;
        break;
      }
    if (!axis_lane) continue;
    const Eigen::Vector2d u = (axis_lane->nodes.back().position - axis_lane->nodes.front().position).normalized();
    Eigen::Vector2d m = Left(u);
    auto centroid = [](const PlannerLane& l) {
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (const auto& n : l.nodes) c += n.position;
      return Eigen::Vector2d(c / double(std::max<size_t>(1, l.nodes.size())));
    };
    std::vector<const PlannerLane*> lanes;
    for (const auto& l : part.lanes)
      if (!l.nodes.empty()) lanes.push_back(&l);
    if (lanes.size() >= 2 && (centroid(*lanes[1]) - centroid(*lanes[0])).dot(m) < 0) m = -m;

    std::vector<BorderGroup> groups;
    groups.push_back({BorderKind::kBeyondLastLane, m, lanes.back()->nodes, lanes.back()->lane_id});
    groups.push_back({BorderKind::kBeforeFirstLane, -m, lanes.front()->nodes, lanes.front()->lane_id});
    for (int sign : {-1, +1}) {
      const BorderKind kind = sign < 0 ? BorderKind::kLaneStarts : BorderKind::kLaneEnds;
      const Eigen::Vector2d outward = double(sign) * u;
      // One end node per lane, in lane order; a jump across the border starts a new group.
      BorderGroup current{kind, outward, {}, std::nullopt};
      double ref = 0.0;
      for (const PlannerLane* l : lanes) {
        const PlannerNode* best = &l->nodes.front();
        for (const auto& n : l->nodes)
          if (n.position.dot(outward) > best->position.dot(outward)) best = &n;
        const double proj = best->position.dot(outward);
        if (!current.nodes.empty() && std::abs(proj - ref) > o.end_group_tolerance) {
          groups.push_back(current);
          current.nodes.clear();
        }
        if (current.nodes.empty()) ref = proj;
        current.nodes.push_back(*best);
      }
      if (!current.nodes.empty()) groups.push_back(current);
    }

    for (const BorderGroup& grp : groups) {
      const Eigen::Vector2d ow = grp.outward, d = Left(ow);
      double c = -std::numeric_limits<double>::infinity();
      double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
      for (const auto& n : grp.nodes) {
        c = std::max(c, n.position.dot(ow));
        t_lo = std::min(t_lo, n.position.dot(d));
        t_hi = std::max(t_hi, n.position.dot(d));
      }
      c += o.lane_distance;
      t_lo -= o.border_tolerance;
      t_hi += o.border_tolerance;
      auto at = [&](double off, double t) -> Eigen::Vector2d { return off * ow + t * d; };
      // Stretches of the first lane where the body fits over known-free cells.
      const int n = int(std::floor((t_hi - t_lo) / step));
      int run_begin = -1;
      for (int i = 0; i <= n + 1; ++i) {
        const bool ok = i <= n && checker.IsValidExact(at(c, t_lo + i * step), o.lane_margin);
        if (ok && run_begin < 0) run_begin = i;
        if (ok || run_begin < 0) continue;
        const double ta = t_lo + run_begin * step, tb = t_lo + (i - 1) * step;
        run_begin = -1;
        if (tb - ta < o.min_lane_length - 1e-9) continue;
        for (int dir : {+1, -1}) {
          PartCandidate cand;
          cand.parent_part = part.part_id;
          cand.border = grp.kind;
          cand.border_lane_id = grp.lane_id;
          const double t_start = dir > 0 ? ta : tb, t_end = dir > 0 ? tb : ta;
          const Eigen::Vector2d heading = double(dir) * d;
          const Eigen::Vector2d s = at(c, t_start);
          cand.start = Pose2(s.x(), s.y(), std::atan2(heading.y(), heading.x()));
          cand.first_lane_length = tb - ta;
          cand.side = Left(heading).dot(ow) > 0 ? +1 : -1;
          std::vector<std::pair<double, int>> border;
          for (const auto& bn : grp.nodes) {
            const double t = bn.position.dot(d);
            if (t >= ta - o.border_tolerance && t <= tb + o.border_tolerance) border.push_back({dir * t, bn.id});
          }
          std::sort(border.begin(), border.end());
          for (const auto& b : border) cand.border_node_ids.push_back(b.second);
          // Predict the part: lane k+1 starts at lane k's end and runs back, never past lane k's start.
          double ls = t_start, le = t_end;
          cand.predicted_lanes.push_back({at(c, ls), at(c, le)});
          for (int k = 1; k < o.max_predicted_lanes; ++k) {
            const double off = c + k * o.lane_distance;
            // The lane switch at the end of lane k-1 must be drivable.
            bool switch_ok = true;
            for (double s2 = 0.0; s2 <= o.lane_distance + 1e-9 && switch_ok; s2 += step)
              switch_ok = may_drive(at(off - o.lane_distance + s2, le));
            if (!switch_ok) break;
            const double sgn = ls < le ? -1.0 : 1.0;  // back toward the previous start
            double t = le;
            while ((sgn < 0 ? t - step >= ls - 1e-9 : t + step <= ls + 1e-9) && may_drive(at(off, t + sgn * step)))
              t += sgn * step;
            if (std::abs(t - le) < o.min_lane_length - 1e-9) break;
            const double new_s = le, new_e = t;
            ls = new_s;
            le = new_e;
            cand.predicted_lanes.push_back({at(off, ls), at(off, le)});
          }
          // Gain: uncleaned floor under the port along the predicted lanes, each cell once.
          std::vector<uint8_t> seen(g.size(), 0);
          double gain_cells = 0.0;
          for (const auto& [a, b] : cand.predicted_lanes) {
            const Eigen::Vector2d along = (b - a).normalized(), across = Left(along);
            const double len = (b - a).norm();
            for (double s2 = 0.0; s2 <= len + 1e-9; s2 += step) {
              for (double w = -0.5 * o.port_width; w <= 0.5 * o.port_width + 1e-9; w += step) {
                const Eigen::Vector2d p = a + s2 * along + w * across;
                int cc = 0, rr = 0;
                g.CellOf(p.x(), p.y(), &cc, &rr);
                if (!g.Contains(cc, rr)) continue;
                const size_t idx = g.Index(cc, rr);
                if (seen[idx]) continue;
                seen[idx] = 1;
                const CellState st = belief.cells[idx];
                if (st == CellState::kOccupied) continue;
                if (view.cleaned->PassesAt(g.CellCenter(cc, rr)) > 0) continue;
                gain_cells += st == CellState::kFree ? 1.0 : o.unknown_weight;
              }
            }
          }
          cand.gain_m2 = gain_cells * g.cell_area();
          out.push_back(std::move(cand));
        }
      }
    }
  }
  return out;
}

}  // namespace meander::planner
