#include "meander/planner/coverage_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "meander/core/angles.hpp"
#include "meander/occupancy/distance_transform.hpp"
#include "meander/occupancy/wall_axis.hpp"
#include "meander/planner/cell_tour.hpp"
#include "meander/planner/grid_ways.hpp"

namespace meander::planner {
namespace {

using occupancy::CellState;
using occupancy::GridGeometry;

// Inside the walls: what a fill from the start reaches through centres the body fits (at least
// `body` from every cell a beam saw occupied), and the floor within `body` of those. A gap in a
// wall narrower than the body (a beam that missed a stretch of wall, a corner seen from one
// side) does not let the fill out; a way the body could take does. If the fill leaks out to the
// grid's edge anyway (a wall the robot did not see whole), the known-free floor only.
std::vector<uint8_t> InsideWalls(const occupancy::OccupancyGrid2D& grid, const std::vector<float>& to_occupied,
                                 const Eigen::Vector2d& start, double body) {
  const GridGeometry& g = grid.geometry;
  std::vector<uint8_t> reach(g.size(), 0), inside(g.size(), 0);
  int c0 = 0, r0 = 0;
  g.CellOf(start.x(), start.y(), &c0, &r0);
  if (!g.Contains(c0, r0)) return inside;
  auto fits = [&](size_t i) { return grid.cells[i] != CellState::kOccupied && to_occupied[i] >= body; };
  // The start may be closer to a wall than the body's radius by the estimate: begin at the
  // nearest cell that fits, within a body's radius.
  size_t first = g.Index(c0, r0);
  if (!fits(first)) {
    const int k = int(std::ceil(body / g.resolution));
    double best = 1e18;
    for (int dr = -k; dr <= k; ++dr)
      for (int dc = -k; dc <= k; ++dc) {
        if (!g.Contains(c0 + dc, r0 + dr)) continue;
        const size_t j = g.Index(c0 + dc, r0 + dr);
        const double d2 = double(dc * dc + dr * dr);
        if (fits(j) && d2 < best) {
          best = d2;
          first = j;
        }
      }
    if (!fits(first)) return inside;
  }
  bool leaked = false;
  std::vector<size_t> stack = {first};
  reach[first] = 1;
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
    if (c == 0 || r == 0 || c == g.width - 1 || r == g.height - 1) leaked = true;
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nb) {
      const int nc = c + d[0], nr = r + d[1];
      if (!g.Contains(nc, nr)) continue;
      const size_t j = g.Index(nc, nr);
      if (reach[j] || !fits(j)) continue;
      reach[j] = 1;
      stack.push_back(j);
    }
  }
  if (leaked) {
    for (size_t i = 0; i < g.size(); ++i) inside[i] = grid.cells[i] == CellState::kFree;
    return inside;
  }
  const std::vector<float> to_reach = occupancy::DistanceToMask(g, reach);
  for (size_t i = 0; i < g.size(); ++i)
    inside[i] = grid.cells[i] != CellState::kOccupied && to_reach[i] <= body + 0.5 * g.resolution;
  return inside;
}

// The cells whose centres lie inside a closed polygon (even-odd rule), row by row.
std::vector<uint8_t> InsidePolygon(const GridGeometry& g, const std::vector<Eigen::Vector2d>& poly) {
  std::vector<uint8_t> in(g.size(), 0);
  if (poly.size() < 3) return in;
  std::vector<double> xs;
  for (int r = 0; r < g.height; ++r) {
    const double y = g.origin_y + (r + 0.5) * g.resolution;
    xs.clear();
    for (size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d& a = poly[k];
      const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
      if ((a.y() <= y) == (b.y() <= y)) continue;
      xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int c0 = std::max(0, int(std::ceil((xs[k] - g.origin_x) / g.resolution - 0.5)));
      const int c1 = std::min(g.width - 1, int(std::floor((xs[k + 1] - g.origin_x) / g.resolution - 0.5)));
      for (int c = c0; c <= c1; ++c) in[g.Index(c, r)] = 1;
    }
  }
  return in;
}

// Rooms for every inside cell: known-free cells keep their room, the rest (unknown floor inside
// the walls) take the room of the nearest labelled cell by a breadth-first fill.
std::vector<int> LabelInside(const GridGeometry& g, const std::vector<int>& label, const std::vector<uint8_t>& inside) {
  std::vector<int> out(g.size(), -1);
  std::vector<size_t> frontier;
  for (size_t i = 0; i < g.size(); ++i) {
    if (inside[i] && label[i] >= 0) {
      out[i] = label[i];
      frontier.push_back(i);
    }
  }
  for (size_t head = 0; head < frontier.size(); ++head) {
    const size_t i = frontier[head];
    const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nb) {
      const int nc = c + d[0], nr = r + d[1];
      if (!g.Contains(nc, nr)) continue;
      const size_t j = g.Index(nc, nr);
      if (!inside[j] || out[j] >= 0) continue;
      out[j] = out[i];
      frontier.push_back(j);
    }
  }
  return out;
}

double SweepCost(const std::vector<BoustrophedonCell>& cells, double lane_cost) {
  double cost = 0.0;
  for (const BoustrophedonCell& c : cells)
    for (const SweepLane& l : c.lanes) cost += (l.b - l.a).norm() + lane_cost;
  return cost;
}

// Whether map nodes lie beside the first lane a-b, on the side away from `inward` (the cell's
// other lanes), within a lane distance and tolerance, along at least half of its length.
bool Adjoins(const std::vector<Eigen::Vector2d>& nodes, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             const std::optional<Eigen::Vector2d>& inward, double lane_distance, double tolerance) {
  const double len = (b - a).norm();
  if (len < 1e-9) return false;
  const Eigen::Vector2d u = (b - a) / len, left(-u.y(), u.x());
  const double bin = 0.25;
  const int bins = std::max(1, int(std::ceil(len / bin)));
  std::vector<uint8_t> seen(size_t(bins), 0);
  for (const Eigen::Vector2d& n : nodes) {
    const Eigen::Vector2d q = n - a;
    const double t = q.dot(u);
    if (t < -tolerance || t > len + tolerance) continue;
    double off = q.dot(left);
    if (inward) off = -off * (inward->dot(left) >= 0.0 ? 1.0 : -1.0);  // positive away from the cell
    else off = std::abs(off);
    if (off <= -tolerance || off > lane_distance + tolerance) continue;
    seen[size_t(std::clamp(int(t / bin), 0, bins - 1))] = 1;
  }
  int count = 0;
  for (uint8_t s : seen) count += s;
  return 2 * count >= bins;
}

}  // namespace

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> StepLanes(const CoveragePlan& plan, const PlannedStep& step) {
  return DrivenLanes(plan.cells[step.cell].cell, step.corner);
}

CoveragePlan PlanCoverage(const CoveragePlanInput& in, const CoveragePlannerOptions& options) {
  const occupancy::OccupancyGrid2D& grid = *in.belief;
  const GridGeometry& g = grid.geometry;
  CoveragePlan plan;
  plan.geometry = g;
  // Centres where the body clears every seen obstacle, and of those the ones where the port
  // sweeps nothing cleaned (half a port from it: the lanes meet cleaned floor edge to edge).
  std::vector<uint8_t> occupied(g.size(), 0), cleaned(g.size(), 0);
  for (size_t i = 0; i < g.size(); ++i) {
    occupied[i] = grid.cells[i] == CellState::kOccupied;
    cleaned[i] = in.cleaned->PassesAt(g.CellCenter(i)) > 0;
  }
  const std::vector<float> to_occupied = occupancy::DistanceToMask(g, occupied);
  std::vector<uint8_t> inside = InsideWalls(grid, to_occupied, in.start, std::min(in.clearance, in.way_clearance));
  if (in.wall_trail.size() >= 3) {
    // The floor inside the loop the edge pass drove along the walls is inside them, seen or not
    // (a belief whose walls have gaps let the fill out: the middle of a large room, beyond the
    // range sensors' reach from the walls, would be left out).
    const std::vector<uint8_t> loop = InsidePolygon(g, in.wall_trail);
    for (size_t i = 0; i < g.size(); ++i) inside[i] = inside[i] || (loop[i] && grid.cells[i] != CellState::kOccupied);
  }
  const std::vector<float> to_cleaned = occupancy::DistanceToMask(g, cleaned);
  const double keep = 0.5 * in.port_width - 0.5 * g.resolution;
  std::vector<uint8_t> drivable(g.size(), 0), open(g.size(), 0), passable(g.size(), 0);
  for (size_t i = 0; i < g.size(); ++i) {
    drivable[i] = inside[i] && to_occupied[i] >= in.clearance;
    open[i] = drivable[i] && to_cleaned[i] >= keep;
    passable[i] = inside[i] && to_occupied[i] >= std::min(in.clearance, in.way_clearance);
  }

  const RoomMap rooms = SegmentRooms(grid, options.rooms);
  plan.room_label = LabelInside(g, rooms.label, inside);
  plan.rooms.resize(size_t(rooms.rooms));
  const double cell_area = g.resolution * g.resolution;
  for (size_t i = 0; i < g.size(); ++i) {
    const int r = plan.room_label[i];
    if (r < 0) continue;
    if (grid.cells[i] == CellState::kFree) plan.rooms[size_t(r)].area_m2 += cell_area;
    if (open[i]) plan.rooms[size_t(r)].open_m2 += cell_area;
  }

  BoustrophedonOptions bo;
  bo.lane_distance = in.lane_distance;
  bo.edge_strip = in.edge_strip;
  bo.edge_min_length = in.min_lane_length;
  auto add_cells = [&](std::vector<BoustrophedonCell> cells, int room) {
    const int offset = int(plan.cells.size());
    for (BoustrophedonCell& c : cells) {
      for (int& nb : c.neighbours) nb += offset;
      plan.cells.push_back({room, std::move(c)});
    }
  };
  if (!options.room_directions || plan.rooms.empty()) {
    for (PlannedRoom& room : plan.rooms) room.direction = in.fallback_direction;
    add_cells(DecomposeBoustrophedon(g, open, in.fallback_direction, bo), -1);
  } else {
    // The walls' direction from the faces of occupied cells only (a room's border with the next
    // room, a door line or a cut of the segmentation, is no wall): the whole belief's, and each
    // room's from the occupied cells round it, within its bounding box. A room within
    // axis_snap of the whole belief's direction takes the belief's (most rooms of a flat share it,
    // and a small room's few faces give a noisier direction).
    std::vector<uint8_t> occupied_mask(g.size(), 0);
    for (size_t i = 0; i < g.size(); ++i) occupied_mask[i] = grid.cells[i] == CellState::kOccupied;
    const std::optional<double> global_axis = occupancy::DominantWallDirection(g, occupied_mask);
    std::vector<uint8_t> mask(g.size(), 0);
    for (size_t r = 0; r < plan.rooms.size(); ++r) {
      PlannedRoom& room = plan.rooms[r];
      if (room.open_m2 <= 0.0) continue;
      int c_lo = g.width, c_hi = -1, r_lo = g.height, r_hi = -1;
      for (size_t i = 0; i < g.size(); ++i) {
        const bool here = plan.room_label[i] == int(r);
        mask[i] = here && open[i];
        if (!here) continue;
        const int c = int(i % size_t(g.width)), row = int(i / size_t(g.width));
        c_lo = std::min(c_lo, c), c_hi = std::max(c_hi, c), r_lo = std::min(r_lo, row), r_hi = std::max(r_hi, row);
      }
      const int pad = 3;
      c_lo = std::max(0, c_lo - pad), r_lo = std::max(0, r_lo - pad);
      c_hi = std::min(g.width - 1, c_hi + pad), r_hi = std::min(g.height - 1, r_hi + pad);
      GridGeometry box = g;
      box.origin_x = g.origin_x + c_lo * g.resolution;
      box.origin_y = g.origin_y + r_lo * g.resolution;
      box.width = c_hi - c_lo + 1;
      box.height = r_hi - r_lo + 1;
      std::vector<uint8_t> box_blocked(box.size(), 0);
      for (int row = 0; row < box.height; ++row)
        for (int c = 0; c < box.width; ++c) box_blocked[box.Index(c, row)] = occupied_mask[g.Index(c_lo + c, r_lo + row)];
      std::optional<double> axis = occupancy::DominantWallDirection(box, box_blocked);
      if (axis && global_axis) {
        double d = std::fmod(std::abs(*axis - *global_axis), 0.5 * kPi);
        d = std::min(d, 0.5 * kPi - d);
        if (d < options.axis_snap) axis = global_axis;
      }
      if (!axis) axis = global_axis;
      room.own_walls = axis.has_value();
      const double a = axis.value_or(in.fallback_direction);
      std::vector<BoustrophedonCell> along = DecomposeBoustrophedon(g, mask, a, bo);
      std::vector<BoustrophedonCell> across = DecomposeBoustrophedon(g, mask, WrapAngle(a + 0.5 * kPi), bo);
      const bool take_across = SweepCost(across, options.lane_cost) < SweepCost(along, options.lane_cost) - 1e-9;
      room.direction = take_across ? WrapAngle(a + 0.5 * kPi) : a;
      add_cells(take_across ? std::move(across) : std::move(along), int(r));
    }
  }

  // Whether each cell's first lane at each corner borders the map (§10.1).
  std::vector<uint8_t> adjoins(plan.cells.size() * 4, 0);
  for (size_t c = 0; c < plan.cells.size(); ++c) {
    if (plan.cells[c].cell.lanes.empty()) continue;
    for (int m = 0; m < 4; ++m) {
      const auto lanes = DrivenLanes(plan.cells[c].cell, m);
      std::optional<Eigen::Vector2d> inward;
      if (lanes.size() > 1) inward = lanes[1].first - lanes[0].first;
      adjoins[c * 4 + size_t(m)] =
          Adjoins(in.nodes, lanes[0].first, lanes[0].second, inward, in.lane_distance, options.border_tolerance);
    }
  }
  std::vector<BoustrophedonCell> cells;
  cells.reserve(plan.cells.size());
  for (const PlannedCell& c : plan.cells) cells.push_back(c.cell);
  // The ways between cells where the body passes (closer to obstacles than a lane keeps): a door
  // or a gap beside a chair that a lane would not take is still a way.
  GridWays ways(g, passable, in.port_width, 0.0);
  const auto entry_cost = [&](size_t c, int m) { return adjoins[c * 4 + size_t(m)] ? 0.0 : options.unadjoined_cost; };
  const CellTour tour = PlanCellTour(ways, cells, in.start, in.end, {}, entry_cost);
  plan.tour_length_m = tour.length_m;
  for (const auto& [c, m] : tour.steps) {
    plan.tour.push_back({c, m, adjoins[c * 4 + size_t(m)] != 0});
    plan.tour_length_m -= entry_cost(c, m);
    for (const SweepLane& l : plan.cells[c].cell.lanes) plan.lane_length_m += (l.b - l.a).norm();
  }
  for (const PlannedCell& c : plan.cells) plan.unreachable_cells += !c.cell.lanes.empty();
  plan.unreachable_cells -= int(plan.tour.size());
  return plan;
}

}  // namespace meander::planner
