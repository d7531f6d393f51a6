#include "meander/planner/room_segmentation.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {

namespace {

// Union-find over cells; each root keeps its basin's peak clearance and cell count.
struct Basins {
  std::vector<int> parent;
  std::vector<float> peak;
  std::vector<int> count;

  explicit Basins(size_t n) : parent(n, -1), peak(n, 0.0f), count(n, 0) {}
  int Find(int i) {
    while (parent[size_t(i)] != i) {
      parent[size_t(i)] = parent[size_t(parent[size_t(i)])];
      i = parent[size_t(i)];
    }
    return i;
  }
  void Start(int i, float clearance) {
    parent[size_t(i)] = i;
    peak[size_t(i)] = clearance;
    count[size_t(i)] = 1;
  }
  void Join(int cell, int root) {
    parent[size_t(cell)] = root;
    ++count[size_t(root)];
  }
  // b's basin into a's (a stays the root).
  void Merge(int a, int b) {
    parent[size_t(b)] = a;
    peak[size_t(a)] = std::max(peak[size_t(a)], peak[size_t(b)]);
    count[size_t(a)] += count[size_t(b)];
  }
};

}  // namespace

RoomMap SegmentRooms(const occupancy::OccupancyGrid2D& belief, const RoomSegmentationOptions& options) {
  const occupancy::GridGeometry& geo = belief.geometry;
  RoomMap rooms;
  rooms.geometry = geo;
  rooms.label.assign(geo.size(), -1);
  std::vector<uint8_t> not_free(geo.size());
  std::vector<int> order;
  for (size_t i = 0; i < geo.size(); ++i) {
    not_free[i] = belief.cells[i] != occupancy::CellState::kFree;
    if (!not_free[i]) order.push_back(int(i));
  }
  if (order.empty()) return rooms;
  const std::vector<float> clearance = occupancy::DistanceToMask(geo, not_free);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return clearance[size_t(a)] > clearance[size_t(b)]; });

  Basins basins(geo.size());
  const double cell_area = geo.cell_area();
  for (const int i : order) {
    const int col = i % geo.width, row = i / geo.width;
    // The basins among the 4-neighbours already flooded (4: a wall's corner is no passage).
    int roots[4];
    int n = 0;
    const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int c = col + dc[k], r = row + dr[k];
      if (!geo.Contains(c, r)) continue;
      const int j = int(geo.Index(c, r));
      if (basins.parent[size_t(j)] < 0) continue;
      const int root = basins.Find(j);
      if (std::find(roots, roots + n, root) == roots + n) roots[n++] = root;
    }
    const float s = clearance[size_t(i)];
    if (n == 0) {
      basins.Start(i, s);
      continue;
    }
    // Into the most open basin it touches; the others meet that one here, at clearance s.
    auto more_open = [&](int a, int b) {
      return basins.peak[size_t(a)] > basins.peak[size_t(b)] || (basins.peak[size_t(a)] == basins.peak[size_t(b)] && a < b);
    };
    for (int k = 1; k < n; ++k)
      if (more_open(roots[k], roots[0])) std::swap(roots[0], roots[k]);
    const int a = roots[0];
    basins.Join(i, a);
    for (int k = 1; k < n; ++k) {
      const int b = roots[k];
      const double smaller_area = std::min(basins.count[size_t(a)], basins.count[size_t(b)]) * cell_area;
      const double larger_peak = std::max(basins.peak[size_t(a)], basins.peak[size_t(b)]);
      if (smaller_area < options.min_room_area || s >= options.saddle_ratio * larger_peak) basins.Merge(a, b);
    }
  }
  // Rooms numbered by their most open cell: the first of the flooding order in each.
  std::vector<int> room_of_root(geo.size(), -1);
  for (const int i : order) {
    const int root = basins.Find(i);
    if (room_of_root[size_t(root)] < 0) room_of_root[size_t(root)] = rooms.rooms++;
    rooms.label[size_t(i)] = room_of_root[size_t(root)];
  }
  return rooms;
}

}  // namespace meander::planner
