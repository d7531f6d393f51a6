#include "meander/planner/wall_islands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {

std::vector<WallIsland> UnfollowedWallIslands(const occupancy::OccupancyGrid2D& grid,
                                              const std::vector<Eigen::Vector2d>& trail,
                                              const WallIslandOptions& o) {
  using occupancy::CellState;
  const occupancy::GridGeometry& g = grid.geometry;
  auto state = [&](int c, int r) { return g.Contains(c, r) ? grid.cells[g.Index(c, r)] : CellState::kUnknown; };
  // Distance of every cell to the nearest trail point (the trail as a mask of its cells).
  std::vector<uint8_t> on_trail(g.size(), 0);
  for (const Eigen::Vector2d& p : trail) {
    int c = 0, r = 0;
    g.CellOf(p.x(), p.y(), &c, &r);
    if (g.Contains(c, r)) on_trail[g.Index(c, r)] = 1;
  }
  const std::vector<float> to_trail = trail.empty() ? std::vector<float>(g.size(), 1e30f)
                                                    : occupancy::DistanceToMask(g, on_trail);
  const int n4[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<uint8_t> seen(g.size(), 0);
  std::vector<WallIsland> out;
  std::vector<size_t> stack, members;
  for (size_t seed = 0; seed < g.size(); ++seed) {
    if (seen[seed] || grid.cells[seed] != CellState::kOccupied) continue;
    // One 8-connected component of occupied cells.
    members.clear();
    stack.assign(1, seed);
    seen[seed] = 1;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          if (!g.Contains(c + dc, r + dr)) continue;
          const size_t j = g.Index(c + dc, r + dr);
          if (!seen[j] && grid.cells[j] == CellState::kOccupied) {
            seen[j] = 1;
            stack.push_back(j);
          }
        }
    }
    // Its rim: occupied cells beside free floor; the followed share; approaches beside the rest.
    WallIsland island;
    int rim = 0, followed = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    std::vector<std::pair<size_t, Eigen::Vector2d>> open_rim;  // cell, outward unit normal
    for (const size_t i : members) {
      const int c = int(i % size_t(g.width)), r = int(i / size_t(g.width));
      Eigen::Vector2d normal = Eigen::Vector2d::Zero();
      bool beside_free = false;
      for (const auto& d : n4)
        if (state(c + d[0], r + d[1]) == CellState::kFree) {
          normal += Eigen::Vector2d(d[0], d[1]);
          beside_free = true;
        }
      if (!beside_free) continue;
      ++rim;
      sum += g.CellCenter(c, r);
      if (to_trail[i] <= o.followed_reach) {
        ++followed;
      } else if (normal.norm() > 0.5) {
        open_rim.push_back({i, normal.normalized()});
      }
    }
    island.rim_m = rim * g.resolution;
    if (rim == 0 || island.rim_m < o.min_rim) continue;
    island.followed_share = double(followed) / double(rim);
    if (island.followed_share > o.max_followed_share) continue;
    island.centroid = sum / double(rim);
    for (const auto& [i, n] : open_rim) {
      const Eigen::Vector2d p = g.CellCenter(i) + o.approach_distance * n;
      if (grid.AtPoint(p) != CellState::kFree) continue;
      if (std::any_of(island.approaches.begin(), island.approaches.end(),
                      [&](const Pose2& a) { return (a.position() - p).norm() < o.approach_spacing; }))
        continue;
      // The island on the left: heading = the outward normal turned counterclockwise by 90°.
      island.approaches.emplace_back(p.x(), p.y(), std::atan2(n.x(), -n.y()));
    }
    out.push_back(std::move(island));
  }
  std::stable_sort(out.begin(), out.end(), [](const WallIsland& a, const WallIsland& b) { return a.rim_m > b.rim_m; });
  return out;
}

}  // namespace meander::planner
