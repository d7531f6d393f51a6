#include "meander/planner/part_candidate_generator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <tuple>
#include <limits>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;

// [m] spacing of the cleaned-floor checks along predicted lanes (the part checks every cycle,
// about 1 cm; half a node distance keeps a decision's cost bounded).
constexpr double kStopStep = 0.05;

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
  int part_id = 0;
  // Frontier groups: the line is given (offset along outward, stretch limits along it) and every
  // point of it must stay near some node.
  bool frontier = false;
  double offset = 0.0, t_lo = 0.0, t_hi = 0.0;
  // Doorway groups: a first lane that starts at the seed and runs straight away from the nodes
  // (through a door into unvisited space), in direction `forward` along the line.
  bool doorway = false;
  int forward = +1;
  // Free-floor groups: a frontier line that need not stay near nodes.
  bool free_floor = false;
  // Wall groups (free-floor lines close to a wall): the lane must lie over known-free floor, for
  // the predictor's clearance from occupied cells is too conservative this close to the wall.
  bool wall = false;
};

}  // namespace

const char* ToString(BorderKind k) {
  switch (k) {
    case BorderKind::kBeyondLastLane: return "beyond_last_lane";
    case BorderKind::kBeforeFirstLane: return "before_first_lane";
    case BorderKind::kLaneStarts: return "lane_starts";
    case BorderKind::kLaneEnds: return "lane_ends";
    case BorderKind::kNodeFrontier: return "node_frontier";
    case BorderKind::kFreeFloor: return "free_floor";
    case BorderKind::kAlongWall: return "along_wall";
  }
  return "?";
}

PartCandidateGenerator::PartCandidateGenerator(const PartCandidateOptions& options) : options_(options) {}

std::vector<PartCandidate> PartCandidateGenerator::Generate(const PlanningView& view) const {
  return GenerateImpl(view, false);
}

std::vector<PartCandidate> PartCandidateGenerator::GenerateFreeFloor(const PlanningView& view) const {
  return GenerateImpl(view, true);
}

std::vector<PartCandidate> PartCandidateGenerator::GenerateImpl(const PlanningView& view, bool free_floor) const {
  assert(view.belief && view.checker && view.cleaned);
  const PartCandidateOptions& o = options_;
  const occupancy::OccupancyGrid2D& belief = *view.belief;
  const FootprintChecker& checker = *view.checker;
  const occupancy::GridGeometry& g = belief.geometry;
  const double radius = checker.radius();
  const PermissiveClearance permissive(belief);
  auto may_drive = [&](const Eigen::Vector2d& p) { return permissive.At(p) >= radius + o.lane_margin; };
  const double step = 0.5 * g.resolution;
  const PlanningView::CleanedStop& stop = view.cleaned_stop;
  const bool stops = o.predict_cleaned_stops && stop.share > 0.0;
  // MeanderPart::AheadCleaned at body position p heading dir.
  auto ahead_cleaned = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& dir) {
    const Eigen::Vector2d a = p + 0.05 * dir;
    return view.cleaned->CleanedShare(a, a + stop.lookahead * dir, stop.strip) >= stop.share;
  };

  std::vector<PartCandidate> out;
  std::vector<BorderGroup> groups;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> part_axes;  // (u, m) per part, for frontiers
  std::vector<const PlannerPart*> axis_parts;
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

    part_axes.push_back({u, m});
    axis_parts.push_back(&part);
    groups.push_back({BorderKind::kBeyondLastLane, m, lanes.back()->nodes, lanes.back()->lane_id, part.part_id});
    groups.push_back({BorderKind::kBeforeFirstLane, -m, lanes.front()->nodes, lanes.front()->lane_id, part.part_id});
    for (int sign : {-1, +1}) {
      const BorderKind kind = sign < 0 ? BorderKind::kLaneStarts : BorderKind::kLaneEnds;
      const Eigen::Vector2d outward = double(sign) * u;
      // One end node per lane, in lane order; a jump across the border starts a new group.
      BorderGroup current{kind, outward, {}, std::nullopt, part.part_id};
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

  }

  // Frontier candidates (for parts too irregular for the four straight borders): from every node,
  // one lane distance along its part's axes, where the floor is known free and not yet cleaned,
  // a first lane across that direction — as long as it stays within reach of the nodes.
  std::vector<float> node_dist;
  if (o.frontier_candidates && !view.parts.empty()) {
    std::vector<uint8_t> mask(g.size(), 0);
    for (const PlannerPart& part : view.parts)
      for (const auto& l : part.lanes)
        for (const auto& n : l.nodes) {
          int c = 0, r = 0;
          g.CellOf(n.position.x(), n.position.y(), &c, &r);
          if (g.Contains(c, r)) mask[g.Index(c, r)] = 1;
        }
    node_dist = occupancy::DistanceToMask(g, mask);
    std::vector<std::tuple<int, int, int>> seen_starts;
    for (size_t k = 0; k < axis_parts.size(); ++k) {
      const auto [u, m] = part_axes[k];
      const Eigen::Vector2d dirs[4] = {u, -u, m, -m};
      for (const auto& l : axis_parts[k]->lanes)
        for (const auto& n : l.nodes)
          for (int di = 0; di < 4; ++di) {
            const Eigen::Vector2d ow = dirs[di];
            const Eigen::Vector2d p = n.position + o.lane_distance * ow;
            // Quantised start and direction: one frontier line per 0.3 m of border and direction.
            const std::tuple<int, int, int> key{int(std::floor(p.dot(ow) / 0.1)),
                                                int(std::floor(p.dot(Left(ow)) / o.lane_distance)), di + 4 * int(k)};
            if (std::find(seen_starts.begin(), seen_starts.end(), key) != seen_starts.end()) continue;
            int pc = 0, pr = 0;
            g.CellOf(p.x(), p.y(), &pc, &pr);
            if (!g.Contains(pc, pr) || node_dist[g.Index(pc, pr)] < o.lane_distance - 1.5 * g.resolution) continue;
            if (view.cleaned->PassesAt(p) > 0 || !checker.IsValidExact(p, o.lane_margin)) continue;
            seen_starts.push_back(key);
            BorderGroup grp{BorderKind::kNodeFrontier, ow, {}, std::nullopt, axis_parts[k]->part_id};
            grp.frontier = true;
            grp.offset = p.dot(ow);
            const double t0 = p.dot(Left(ow));
            grp.t_lo = t0 - 10.0;
            grp.t_hi = t0 + 10.0;
            // The stretch is the run through p; the border nodes are those near the line.
            grp.nodes.push_back(n);
            groups.push_back(grp);
            // And the lane straight on from p, away from the nodes (a door, a corridor), lanes
            // stepping to either side.
            for (int sgn : {-1, +1}) {
              if (!o.doorway_candidates) break;
              BorderGroup door{BorderKind::kNodeFrontier, double(sgn) * Left(ow), {n}, std::nullopt, axis_parts[k]->part_id};
              door.frontier = door.doorway = true;
              door.forward = -sgn;  // Left(outward) = -sgn * ow
              door.offset = p.dot(door.outward);
              const double t0 = p.dot(Left(door.outward));
              door.t_lo = door.t_hi = t0;
              groups.push_back(door);
            }
          }
    }
  }
  if (free_floor) {
    groups.clear();
    if (node_dist.empty()) node_dist.assign(g.size(), std::numeric_limits<float>::infinity());
    const Eigen::Vector2d u = part_axes.empty() ? Eigen::Vector2d(1.0, 0.0) : part_axes.front().first;
    const Eigen::Vector2d dirs[4] = {u, -u, Left(u), -Left(u)};
    const int stride = std::max(1, int(std::lround(o.free_floor_spacing / g.resolution)));
    // One group per (direction, line, stretch): seeds on a stretch already taken add nothing.
    std::vector<std::tuple<int, long, long>> taken;
    for (int r = stride / 2; r < g.height; r += stride)
      for (int cc = stride / 2; cc < g.width; cc += stride) {
        const size_t idx = g.Index(cc, r);
        if (belief.cells[idx] != CellState::kFree) continue;
        const Eigen::Vector2d p = g.CellCenter(cc, r);
        // Seeds on cleaned floor too: the known-free floor is mostly where the body has been
        // (8 beams of 1 m see little more), and a lane from there into unseen floor is how the
        // robot gets on; what counts is the uncleaned floor the predicted part sweeps (the gain).
        if (!checker.IsValidExact(p, o.lane_margin)) continue;
        for (int di = 0; di < 4; ++di) {
          const Eigen::Vector2d ow = dirs[di], d = Left(ow);
          const double off = p.dot(ow), t0 = p.dot(d);
          // Exact fit on known-free cells, and the predictor's own (conservative) clearance, so
          // that the lane switch at either end is drivable in the prediction too.
          auto fits = [&](double t) {
            const Eigen::Vector2d q = off * ow + t * d;
            return checker.IsValidExact(q, o.lane_margin) && may_drive(q);
          };
          double lo = t0, hi = t0;
          while (hi - lo < 50.0 && fits(lo - step)) lo -= step;
          while (hi - lo < 50.0 && fits(hi + step)) hi += step;
          // Known free for at least a lane distance (the transit's goal and the lane's start);
          // the lane may go on over floor not seen occupied (below), as doorway lanes do.
          if (hi - lo < o.lane_distance - 1e-9) continue;
          const std::tuple<int, long, long> key{di, std::lround(off / g.resolution), std::lround(lo / step)};
          if (std::find(taken.begin(), taken.end(), key) != taken.end()) continue;
          taken.push_back(key);
          BorderGroup grp{BorderKind::kFreeFloor, ow, {}, std::nullopt, -1};
          grp.frontier = grp.free_floor = true;
          grp.offset = off;
          grp.t_lo = lo;
          grp.t_hi = hi;
          groups.push_back(grp);
        }
      }
  }
  if (o.wall_candidates) {
    // First lanes along walls the robot has seen (§4.1: the first lane of a part runs along a
    // wall), as close as the body keeps lane_margin from it: they clean the strip along the wall
    // that lanes ending a front stop before it, or stepping a lane distance beside it, leave.
    // The line is through a known-free point whose body almost touches an occupied cell; lanes
    // step away from the wall.
    const Eigen::Vector2d u = part_axes.empty() ? Eigen::Vector2d(1.0, 0.0) : part_axes.front().first;
    const Eigen::Vector2d walls[4] = {u, -u, Left(u), -Left(u)};
    // Every cell is a seed: the band of lines close enough to a wall (wall_gap) is about a cell wide.
    const int stride = 1;
    const double reach = radius + o.lane_margin + o.wall_gap;
    std::vector<std::tuple<int, long, long>> taken;
    for (int r = 0; r < g.height; r += stride)
      for (int cc = 0; cc < g.width; cc += stride) {
        if (belief.cells[g.Index(cc, r)] != CellState::kFree) continue;
        const Eigen::Vector2d p = g.CellCenter(cc, r);
        if (!checker.IsValidExact(p, o.lane_margin)) continue;
        for (int di = 0; di < 4; ++di) {
          const Eigen::Vector2d w = walls[di];
          // The lane's centre may lie on cleaned floor; what matters is the strip between it
          // and the wall, under the port's outer half.
          if (view.cleaned->PassesAt(p + 0.5 * o.port_width * w) > 0) continue;
          bool wall = false;
          for (double s2 = radius; s2 <= reach + 1e-9 && !wall; s2 += step) wall = belief.AtPoint(p + s2 * w) == CellState::kOccupied;
          if (!wall) continue;
          const Eigen::Vector2d ow = -w, d = Left(ow);
          const double off = p.dot(ow), t0 = p.dot(d);
          auto fits = [&](double t) { return checker.IsValidExact(off * ow + t * d, o.lane_margin); };
          double lo = t0, hi = t0;
          while (hi - lo < 50.0 && fits(lo - step)) lo -= step;
          while (hi - lo < 50.0 && fits(hi + step)) hi += step;
          if (hi - lo < o.min_lane_length - 1e-9) continue;
          const std::tuple<int, long, long> key{di, std::lround(off / g.resolution), std::lround(lo / step)};
          if (std::find(taken.begin(), taken.end(), key) != taken.end()) continue;
          taken.push_back(key);
          BorderGroup grp{BorderKind::kAlongWall, ow, {}, std::nullopt, -1};
          grp.frontier = grp.free_floor = grp.wall = true;
          grp.offset = off;
          grp.t_lo = lo;
          grp.t_hi = hi;
          groups.push_back(grp);
        }
      }
    if (node_dist.empty()) node_dist.assign(g.size(), std::numeric_limits<float>::infinity());
  }
  auto near_nodes = [&](const Eigen::Vector2d& p) {
    int c = 0, r = 0;
    g.CellOf(p.x(), p.y(), &c, &r);
    return g.Contains(c, r) && node_dist[g.Index(c, r)] <= o.lane_distance + o.border_tolerance;
  };
  std::vector<PlannerNode> all_nodes;
  for (const PlannerPart& part : view.parts)
    for (const auto& l : part.lanes) all_nodes.insert(all_nodes.end(), l.nodes.begin(), l.nodes.end());

  {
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
      // The start stays within border_tolerance of the border nodes; the far end may run on by
      // first_lane_overrun (checked per direction below).
      const double nodes_lo = t_lo - o.border_tolerance, nodes_hi = t_hi + o.border_tolerance;
      t_lo -= std::max(o.border_tolerance, o.first_lane_overrun);
      t_hi += std::max(o.border_tolerance, o.first_lane_overrun);
      auto at = [&](double off, double t) -> Eigen::Vector2d { return off * ow + t * d; };
      // From t0 toward t1 on the line at offset off, while the strip ahead is (cleaned = true)
      // or is not (false) cleaned; where that stops.
      auto run_while = [&](double off, double t0, double t1, bool cleaned) {
        const double sgn = t1 >= t0 ? 1.0 : -1.0;
        double t = t0;
        while (sgn * (t1 - t) > 1e-9 && ahead_cleaned(at(off, t), sgn * d) == cleaned)
          t += sgn * std::min(kStopStep, std::abs(t1 - t));
        return t;
      };
      double known_lo = -std::numeric_limits<double>::infinity(), known_hi = -known_lo;  // free-floor groups
      if (grp.doorway) {
        c = grp.offset;
        const double t0 = grp.t_lo;
        // Known free for the first lane distance (the transit's goal and the part's start), then
        // anything not seen occupied: beyond a door the robot has seen only a beam's length.
        auto good = [&](double t) {
          return std::abs(t - t0) <= o.lane_distance ? checker.IsValidExact(at(c, t), o.lane_margin) : may_drive(at(c, t));
        };
        double t1 = t0;
        while (std::abs(t1 - t0) < o.max_doorway_lane && good(t1 + grp.forward * step)) t1 += grp.forward * step;
        t_lo = std::min(t0, t1);
        t_hi = std::max(t0, t1);
      } else if (grp.frontier) {
        // The run through the seed point: walk both ways while the body fits and nodes are near.
        c = grp.offset;
        const double t0 = 0.5 * (grp.t_lo + grp.t_hi);
        auto good = [&](double t) {
          return checker.IsValidExact(at(c, t), o.lane_margin) &&
                 (grp.wall || (grp.free_floor ? may_drive(at(c, t)) : near_nodes(at(c, t))));
        };
        t_lo = t_hi = t0;
        while (t_lo - step >= grp.t_lo && good(t_lo - step)) t_lo -= step;
        while (t_hi + step <= grp.t_hi && good(t_hi + step)) t_hi += step;
        if (grp.free_floor) {
          // The range sensors see only about 1 m along 8 beams: known-free runs are short. The
          // lane starts on known floor and runs on over floor not seen occupied (the part senses
          // what is there), at most max_doorway_lane beyond it.
          known_lo = t_lo;
          known_hi = t_hi;
          while (!grp.wall && t_hi - known_hi < o.max_doorway_lane && may_drive(at(c, t_hi + step))) t_hi += step;
          while (!grp.wall && known_lo - t_lo < o.max_doorway_lane && may_drive(at(c, t_lo - step))) t_lo -= step;
        }
      }
      // Stretches of the first lane where the body fits over known-free cells.
      const int n = int(std::floor((t_hi - t_lo) / step));
      int run_begin = -1;
      for (int i = 0; i <= n + 1; ++i) {
        const bool ok = i <= n && (grp.frontier || checker.IsValidExact(at(c, t_lo + i * step), o.lane_margin));
        if (ok && run_begin < 0) run_begin = i;
        if (ok || run_begin < 0) continue;
        const double run_a = t_lo + run_begin * step, run_b = t_lo + (i - 1) * step;
        run_begin = -1;
        for (int dir : {+1, -1}) {
          if (grp.doorway && dir != grp.forward) continue;
          double ta = run_a, tb = run_b;
          if (grp.free_floor) {
            // The start on known-free floor.
            if (dir > 0) ta = std::max(ta, known_lo);
            else tb = std::min(tb, known_hi);
          }
          if (!grp.frontier) {
            // Driven +d the start is ta: not before the nodes' reach, the end not past the overrun.
            if (dir > 0) {
              ta = std::max(ta, nodes_lo);
              tb = std::min(tb, nodes_hi - o.border_tolerance + o.first_lane_overrun);
            } else {
              tb = std::min(tb, nodes_hi);
              ta = std::max(ta, nodes_lo + o.border_tolerance - o.first_lane_overrun);
            }
          }
          if (tb - ta < o.min_lane_length - 1e-9) continue;
          PartCandidate cand;
          cand.parent_part = grp.part_id;
          cand.border = grp.kind;
          cand.border_lane_id = grp.lane_id;
          const double t_start = dir > 0 ? ta : tb, t_end = dir > 0 ? tb : ta;
          const Eigen::Vector2d heading = double(dir) * d;
          const Eigen::Vector2d s = at(c, t_start);
          cand.start = Pose2(s.x(), s.y(), std::atan2(heading.y(), heading.x()));
          cand.first_lane_length = tb - ta;
          cand.side = Left(heading).dot(ow) > 0 ? +1 : -1;
          std::vector<std::pair<double, int>> border;
          if (grp.doorway) {
            border.push_back({0.0, grp.nodes.front().id});
          } else if (grp.frontier) {
            // Every node within reach of the first lane serves as its "previous lane".
            for (const auto& bn : all_nodes) {
              const double t = bn.position.dot(d), off = bn.position.dot(ow);
              if (t >= ta - o.border_tolerance && t <= tb + o.border_tolerance && off < c &&
                  c - off <= o.lane_distance + o.border_tolerance)
                border.push_back({dir * t, bn.id});
            }
          } else {
            for (const auto& bn : grp.nodes) {
              const double t = bn.position.dot(d);
              if (t >= ta - o.border_tolerance && t <= tb + o.border_tolerance) border.push_back({dir * t, bn.id});
            }
          }
          std::sort(border.begin(), border.end());
          for (const auto& b : border) cand.border_node_ids.push_back(b.second);
          // Predict the part: lane k+1 starts at lane k's end and runs back, never past lane k's
          // start; every lane ends where the part's own would at cleaned floor.
          double ls = t_start, le = t_end;
          if (stops) {
            // The first lane drives over the cleaned floor at its start (the cleaner's
            // first_lane_cleaned_skip) and ends at the next cleaned floor after it.
            le = run_while(c, run_while(c, t_start, t_end, true), t_end, false);
          }
          cand.predicted_lanes.push_back({at(c, ls), at(c, le)});
          const bool first_lane_short = stops && std::abs(le - ls) < stop.min_lane - 1e-9;
          for (int k = 1; k < o.max_predicted_lanes && !first_lane_short; ++k) {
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
            if (stops) {
              t = run_while(off, le, t, false);
              if (std::abs(t - le) < stop.min_lane - 1e-9) break;  // the part ends there
            }
            if (std::abs(t - le) < o.min_lane_length - 1e-9) break;
            const double new_s = le, new_e = t;
            ls = new_s;
            le = new_e;
            cand.predicted_lanes.push_back({at(off, ls), at(off, le)});
          }
          // Gain: uncleaned floor under the port along the predicted lanes, each cell once.
          std::vector<uint8_t> seen(g.size(), 0);
          double gain_cells = 0.0, swept_cells = 0.0;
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
                swept_cells += 1.0;
                if (view.deferred && (*view.deferred)[idx]) continue;
                if (view.cleaned->PassesAt(g.CellCenter(cc, rr)) > 0) continue;
                gain_cells += st == CellState::kFree ? 1.0 : o.unknown_weight;
              }
            }
          }
          cand.gain_m2 = gain_cells * g.cell_area();
          cand.swept_m2 = swept_cells * g.cell_area();
          if (grp.free_floor && cand.gain_m2 <= 0.0) continue;  // seeded on cleaned floor, sweeping only that
          out.push_back(std::move(cand));
        }
      }
    }
  }
  return out;
}

}  // namespace meander::planner
