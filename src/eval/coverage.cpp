#include "meander/eval/coverage.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/occupancy/wall_axis.hpp"
#include "meander/occupancy/distance_transform.hpp"

namespace meander::eval {

occupancy::GridGeometry ToOccupancyGeometry(const world::GridGeometry& g) {
  occupancy::GridGeometry o;
  o.width = g.width;
  o.height = g.height;
  o.resolution = g.resolution;
  o.origin_x = g.origin_x;
  o.origin_y = g.origin_y;
  return o;
}

namespace {

// Collision-free centres for a body of `radius`, 4-connected to the dock's cell (or the nearest
// such centre within 0.1 m of the dock). Empty mask when there is none; *dock_valid tells whether
// the dock's own cell was one.
std::vector<uint8_t> ReachableCentres(const occupancy::GridGeometry& g, const std::vector<uint8_t>& blocked,
                                      const std::vector<float>& dist, const Pose2& dock, double radius,
                                      bool* dock_valid) {
  std::vector<uint8_t> valid(g.size(), 0);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      // Outside the grid counts as blocking too (the simulator never lets the robot leave it).
      const double to_edge = g.resolution * std::min({c, r, g.width - 1 - c, g.height - 1 - r});
      const size_t i = g.Index(c, r);
      valid[i] = !blocked[i] && dist[i] - 0.5 * g.resolution >= radius && to_edge >= radius;
    }
  int dc = 0, dr = 0;
  g.CellOf(dock.x, dock.y, &dc, &dr);
  size_t seed = g.size();
  *dock_valid = false;
  if (g.Contains(dc, dr) && valid[g.Index(dc, dr)]) {
    seed = g.Index(dc, dr);
    *dock_valid = true;
  } else {
    const int k = int(std::ceil(0.1 / g.resolution));
    double best = 1e300;
    for (int r = dr - k; r <= dr + k; ++r)
      for (int c = dc - k; c <= dc + k; ++c) {
        if (!g.Contains(c, r) || !valid[g.Index(c, r)]) continue;
        const double d = (g.CellCenter(c, r) - dock.position()).norm();
        if (d <= 0.1 && d < best) {
          best = d;
          seed = g.Index(c, r);
        }
      }
  }
  std::vector<uint8_t> reached(g.size(), 0);
  if (seed == g.size()) return reached;
  std::vector<size_t> stack = {seed};
  reached[seed] = 1;
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nb) {
      const int nc = c + d[0], nr = r + d[1];
      if (!g.Contains(nc, nr)) continue;
      const size_t j = g.Index(nc, nr);
      if (valid[j] && !reached[j]) {
        reached[j] = 1;
        stack.push_back(j);
      }
    }
  }
  return reached;
}

}  // namespace

CleanableFloor ComputeCleanableFloor(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& o) {
  CleanableFloor f;
  const occupancy::GridGeometry g = ToOccupancyGeometry(plan.grid);
  f.geometry = g;
  std::vector<uint8_t> blocked(g.size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = plan.BlocksBelow(i, o.robot_height);
  const std::vector<float> dist = occupancy::DistanceToMask(g, blocked);
  f.centre_reachable = ReachableCentres(g, blocked, dist, dock, o.robot_radius, &f.dock_reachable);
  f.cleanable.assign(g.size(), 0);
  f.behind_tight_gap.assign(g.size(), 0);
  const std::vector<float> to_centre = occupancy::DistanceToMask(g, f.centre_reachable);
  for (size_t i = 0; i < g.size(); ++i) {
    f.cleanable[i] = !blocked[i] && to_centre[i] <= 0.5 * o.port_width + 1e-9;
    f.cleanable_cells += f.cleanable[i];
  }
  f.cleanable_m2 = f.cleanable_cells * g.cell_area();
  f.obstacle_distance = dist;
  // The same for a body tight_margin wider: cleanable floor farther beyond what that body still
  // cleans than the margin explains lies behind a gap the real body passes with less than
  // tight_margin to spare. The margin explains up to √2 of itself (in a corner) and half a cell.
  if (o.tight_margin > 0.0 && f.cleanable_cells > 0) {
    bool unused = false;
    const std::vector<float> to_wide = occupancy::DistanceToMask(
        g, ReachableCentres(g, blocked, dist, dock, o.robot_radius + o.tight_margin, &unused));
    const double explained = 0.5 * o.port_width + std::sqrt(2.0) * o.tight_margin + 0.5 * g.resolution;
    size_t tight = 0;
    for (size_t i = 0; i < g.size(); ++i) {
      f.behind_tight_gap[i] = f.cleanable[i] && to_wide[i] > explained + 1e-9;
      tight += f.behind_tight_gap[i];
    }
    f.behind_tight_gap_m2 = tight * g.cell_area();
  }
  return f;
}

CoverageReport EvaluateCoverage(const CleanableFloor& floor, const occupancy::PortCoverage& cleaned) {
  assert(cleaned.passes().size() == floor.cleanable.size());
  CoverageReport rep;
  size_t in = 0, repeated = 0, outside = 0, missed_edge = 0, missed_tight = 0;
  const auto& passes = cleaned.passes();
  const double edge = kEdgeBand + 0.5 * floor.geometry.resolution;
  for (size_t i = 0; i < passes.size(); ++i) {
    if (passes[i] == 0) {
      missed_edge += floor.cleanable[i] && !floor.obstacle_distance.empty() && floor.obstacle_distance[i] <= edge;
      missed_tight += !floor.behind_tight_gap.empty() && floor.behind_tight_gap[i];
      continue;
    }
    if (floor.cleanable[i]) {
      ++in;
      repeated += passes[i] >= 2;
    } else {
      ++outside;
    }
  }
  const double a = floor.geometry.cell_area();
  rep.cleanable_m2 = floor.cleanable_m2;
  rep.cleaned_m2 = in * a;
  rep.cleaned_outside_m2 = outside * a;
  rep.missed_m2 = (floor.cleanable_cells - in) * a;
  rep.missed_edge_m2 = missed_edge * a;
  rep.behind_tight_gap_m2 = floor.behind_tight_gap_m2;
  rep.missed_tight_m2 = missed_tight * a;
  rep.coverage = floor.cleanable_cells ? double(in) / double(floor.cleanable_cells) : 0.0;
  rep.repeated = in ? double(repeated) / double(in) : 0.0;
  return rep;
}

std::optional<Pose2> ChooseDock(const world::FloorPlan& plan, const CoverageOptions& o, double wall_gap) {
  const occupancy::GridGeometry g = ToOccupancyGeometry(plan.grid);
  std::vector<uint8_t> blocked(g.size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = plan.BlocksBelow(i, o.robot_height);
  const std::vector<float> dist = occupancy::DistanceToMask(g, blocked);
  auto clearance = [&](int c, int r) {
    const double to_edge = g.resolution * std::min({c, r, g.width - 1 - c, g.height - 1 - r});
    return std::min(double(dist[g.Index(c, r)]) - 0.5 * g.resolution, to_edge);
  };
  // Positions with room for the body and a little more (a dock must not touch a wall).
  const double need = o.robot_radius + 0.5 * wall_gap;
  std::vector<int> label(g.size(), -1);
  std::vector<size_t> sizes;
  for (size_t s0 = 0; s0 < g.size(); ++s0) {
    const int c0 = int(s0 % size_t(g.width)), r0 = int(s0 / size_t(g.width));
    if (label[s0] >= 0 || blocked[s0] || clearance(c0, r0) < need) continue;
    const int id = int(sizes.size());
    sizes.push_back(0);
    std::vector<size_t> stack = {s0};
    label[s0] = id;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : nb) {
        const int nc = c + d[0], nr = r + d[1];
        if (!g.Contains(nc, nr)) continue;
        const size_t j = g.Index(nc, nr);
        if (label[j] < 0 && !blocked[j] && clearance(nc, nr) >= need) {
          label[j] = id;
          stack.push_back(j);
        }
      }
    }
  }
  if (sizes.empty()) return std::nullopt;
  const int best = int(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < g.size(); ++i)
    if (label[i] == best) centroid += g.CellCenter(i);
  centroid /= double(sizes[best]);
  // The dock faces along the wall, the wall on its left. The clearance gradient says which side
  // the wall is on, but not its direction well enough: central differences of a distance field
  // beside a ragged scanned wall (ROS maps) or a door jamb point up to 20 degrees off it, and
  // the first lane, which starts along the dock's heading, then runs into the wall or away from
  // it (tidybot_home, session 22: 16 degrees, every part of the run tilted). Along a straight
  // wall the clearance stays the same, so the heading is the direction in which it changes least
  // over kAlong either side.
  auto cl_at = [&](int cc, int rr) { return g.Contains(cc, rr) ? clearance(cc, rr) : 0.0; };
  auto cl_interp = [&](const Eigen::Vector2d& q) {  // bilinear between cell centres
    const double fx = (q.x() - g.origin_x) / g.resolution - 0.5, fy = (q.y() - g.origin_y) / g.resolution - 0.5;
    const int c0 = int(std::floor(fx)), r0 = int(std::floor(fy));
    const double tx = fx - c0, ty = fy - r0;
    return (1 - ty) * ((1 - tx) * cl_at(c0, r0) + tx * cl_at(c0 + 1, r0)) +
           ty * ((1 - tx) * cl_at(c0, r0 + 1) + tx * cl_at(c0 + 1, r0 + 1));
  };
  constexpr double kAlong = 0.4;  // [m]
  const double kSnap = DegToRad(10.0);
  const std::optional<double> axis = occupancy::DominantWallDirection(g, blocked);
  struct WallFit {
    double heading = 0.0;
    double deviation = 0.0;  // range of the clearance within kAlong along the heading [m]
  };
  auto fit_wall = [&](int c, int r) {
    Eigen::Vector2d grad(cl_at(c + 1, r) - cl_at(c - 1, r), cl_at(c, r + 1) - cl_at(c, r - 1));
    if (grad.norm() < 1e-9) grad = Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d p = g.CellCenter(c, r);
    const double here = clearance(c, r);
    const int samples = std::max(2, int(std::ceil(kAlong / g.resolution)));
    // The spread of the clearance along a direction: its variance (the direction that changes it
    // least; beside a ragged wall, one a cell in and out, the least squares' difference from the
    // dock's own clearance preferred a direction 6 degrees toward the wall) and its range.
    auto change = [&](double a, double* range) {
      const Eigen::Vector2d u(std::cos(a), std::sin(a));
      double sum = here, sum2 = here * here, lo = here, hi = here;
      for (int k = 1; k <= samples; ++k)
        for (const double s : {-1.0, 1.0}) {
          const double d = cl_interp(p + s * (kAlong * k / samples) * u);
          sum += d;
          sum2 += d * d;
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
      if (range) *range = hi - lo;
      const double n = 2 * samples + 1;
      return sum2 / n - (sum / n) * (sum / n);
    };
    // Directions modulo pi: 1 degree steps, then 0.1 degree steps round the best. Ties keep the
    // first, so that the result is deterministic.
    double best = 0.0, best_change = 1e300;
    for (int k = 0; k < 180; ++k)
      if (const double a = DegToRad(k), ch = change(a, nullptr); ch < best_change) best_change = ch, best = a;
    const double coarse = best;
    for (int k = -10; k <= 10; ++k)
      if (const double a = coarse + DegToRad(0.1 * k), ch = change(a, nullptr); ch < best_change)
        best_change = ch, best = a;
    // A local fit beside a ragged scanned wall is a few degrees off (tidybot_home: 6); the
    // plan's dominant direction is not, and a wall within kSnap of it is taken to follow it.
    if (axis) {
      const double k = std::round((best - *axis) / (0.5 * kPi));
      const double snapped = *axis + k * 0.5 * kPi;
      if (std::abs(best - snapped) <= kSnap) best = snapped;
    }
    WallFit fit;
    change(best, &fit.deviation);
    // The wall on the left: the left normal points against the gradient (away from the wall).
    const Eigen::Vector2d left(-std::sin(best), std::cos(best));
    fit.heading = left.dot(grad) > 0.0 ? best + kPi : best;
    return fit;
  };
  // Beside a wall: clearance within a cell of the body plus the gap. Beside a straight one: the
  // clearance stays within a cell (a ragged scanned wall) of its value kAlong ahead and behind,
  // so that the side beams see a wall there and the edge pass can start from it. The nearest
  // obstacle of a cell by a door jamb's end is the end itself; a dock there (HouseExpo 1f99...,
  // hrl_house, session 16; tidybot_home, session 22) faced round the jamb, and the edge pass
  // found no wall beside the dock and never ran.
  const double target = o.robot_radius + wall_gap;
  auto beside_wall = [&](int c, int r) {
    const double cl = clearance(c, r);
    return cl >= target && cl <= target + g.resolution;
  };
  auto beside_straight_wall = [&](int c, int r) { return fit_wall(c, r).deviation <= g.resolution + 1e-9; };
  size_t pick = g.size();
  for (const bool straight : {true, false}) {
    double pick_d = 1e300;
    for (size_t i = 0; i < g.size(); ++i) {
      if (label[i] != best) continue;
      const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
      if (!beside_wall(c, r)) continue;
      const double d = (g.CellCenter(i) - centroid).norm();
      if (d < pick_d && (!straight || beside_straight_wall(c, r))) {
        pick_d = d;
        pick = i;
      }
    }
    if (pick != g.size()) break;
  }
  if (pick == g.size()) {  // no wall near enough anywhere: the centroid-nearest cell of the region
    double pick_d = 1e300;
    for (size_t i = 0; i < g.size(); ++i)
      if (label[i] == best && (g.CellCenter(i) - centroid).norm() < pick_d) {
        pick_d = (g.CellCenter(i) - centroid).norm();
        pick = i;
      }
  }
  const int c = int(pick % size_t(g.width)), r = int(pick / size_t(g.width));
  const Eigen::Vector2d p = g.CellCenter(c, r);
  return Pose2(p.x(), p.y(), WrapAngle(fit_wall(c, r).heading));
}

}  // namespace meander::eval
