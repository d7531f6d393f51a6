#include "meander/eval/map_error.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::eval {

MapErrorReport EvaluateMapError(const world::FloorPlan& plan, const CleanableFloor& floor,
                                const occupancy::OccupancyGrid2D& belief, const MapErrorOptions& o) {
  MapErrorReport report;
  const occupancy::GridGeometry pg = ToOccupancyGeometry(plan.grid);
  const occupancy::GridGeometry& bg = belief.geometry;
  std::vector<uint8_t> blocking(pg.size(), 0);
  for (size_t i = 0; i < pg.size(); ++i) blocking[i] = plan.BlocksBelow(i, o.body_height);

  // The free floor the robot could see: the non-blocking cells connected to a collision-free
  // centre the dock reaches (the floor under a table is in it, a sealed void is not).
  std::vector<uint8_t> open(pg.size(), 0);
  std::deque<size_t> queue;
  if (floor.geometry.width == pg.width && floor.geometry.height == pg.height)
    for (size_t i = 0; i < pg.size(); ++i)
      if (floor.centre_reachable[i] && !blocking[i]) {
        open[i] = 1;
        queue.push_back(i);
      }
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    const int c = int(i % size_t(pg.width)), r = int(i / size_t(pg.width));
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((!dc && !dr) || !pg.Contains(c + dc, r + dr)) continue;
        const size_t j = pg.Index(c + dc, r + dr);
        if (!open[j] && !blocking[j]) {
          open[j] = 1;
          queue.push_back(j);
        }
      }
  }

  // Found: true boundary cells near a belief wall.
  std::vector<uint8_t> occupied(bg.size(), 0);
  for (size_t i = 0; i < bg.size(); ++i) occupied[i] = belief.cells[i] == occupancy::CellState::kOccupied;
  const std::vector<float> to_belief_wall = bg.size() ? occupancy::DistanceToMask(bg, occupied) : std::vector<float>{};
  report.boundary.assign(pg.size(), 0);
  int found = 0;
  for (int r = 0; r < pg.height; ++r)
    for (int c = 0; c < pg.width; ++c) {
      const size_t i = pg.Index(c, r);
      if (!blocking[i]) continue;
      bool beside_open = false;
      for (int dr = -1; dr <= 1 && !beside_open; ++dr)
        for (int dc = -1; dc <= 1 && !beside_open; ++dc)
          beside_open = pg.Contains(c + dc, r + dr) && open[pg.Index(c + dc, r + dr)];
      if (!beside_open) continue;
      ++report.true_boundary_cells;
      const Eigen::Vector2d p = pg.CellCenter(c, r);
      int bc = 0, br = 0;
      bg.CellOf(p.x(), p.y(), &bc, &br);
      const bool near = bg.Contains(bc, br) && to_belief_wall[bg.Index(bc, br)] <= o.found_distance + 1e-6;
      found += near;
      report.boundary[i] = near ? 1 : 2;
    }
  report.found_share = report.true_boundary_cells ? double(found) / report.true_boundary_cells : 0.0;

  // Far: belief walls away from every true obstacle (outside the plan counts as obstacle).
  const std::vector<float> to_true_obstacle = occupancy::DistanceToMask(pg, blocking);
  report.belief.assign(bg.size(), 0);
  std::vector<double> offsets;
  for (size_t i = 0; i < bg.size(); ++i) {
    if (!occupied[i]) continue;
    const Eigen::Vector2d p = bg.CellCenter(i);
    int pc = 0, pr = 0;
    pg.CellOf(p.x(), p.y(), &pc, &pr);
    const double d = pg.Contains(pc, pr) ? double(to_true_obstacle[pg.Index(pc, pr)]) : 0.0;
    offsets.push_back(d);
    report.belief[i] = d > o.far_distance + 1e-6 ? 2 : 1;
  }
  report.belief_occupied_cells = int(offsets.size());
  if (!offsets.empty()) {
    double sum = 0.0;
    int far = 0;
    for (double d : offsets) {
      sum += d;
      far += d > o.far_distance + 1e-6;
    }
    report.mean_offset_m = sum / double(offsets.size());
    report.far_share = double(far) / double(offsets.size());
    std::sort(offsets.begin(), offsets.end());
    const size_t rank = size_t(std::ceil(0.95 * double(offsets.size())));
    report.p95_offset_m = offsets[std::max<size_t>(rank, 1) - 1];
  }
  return report;
}

}  // namespace meander::eval
