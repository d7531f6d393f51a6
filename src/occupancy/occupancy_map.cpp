#include "meander/occupancy/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "meander/io/atomic_file.hpp"

namespace meander::occupancy {

struct OccupancyMap::Impl {
  explicit Impl(const OccupancyMapOptions& o) : tree(o.resolution) {
    tree.setProbHit(o.prob_hit);
    tree.setProbMiss(o.prob_miss);
    tree.setClampingThresMin(o.clamp_min);
    tree.setClampingThresMax(o.clamp_max);
    tree.setOccupancyThres(o.occupied_threshold);
  }
  octomap::OcTree tree;
  OccupancyMapStats stats;
};

OccupancyMap::OccupancyMap(const OccupancyMapOptions& options)
    : options_(options), impl_(std::make_unique<Impl>(options)) {}
OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;

OccupancyMap OccupancyMap::Clone() const {
  OccupancyMap copy(options_);
  copy.impl_ = std::make_unique<Impl>(*impl_);  // OcTree's copy: nodes, sensor model, clamping
  return copy;
}
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::InsertScan(const Pose2& pose, const RangeScan& scan) {
  octomap::OcTree& tree = impl_->tree;
  const float z = float(options_.sensor_height);
  const octomap::point3d origin(float(pose.x), float(pose.y), z);
  octomap::KeySet free_keys, occupied_keys;
  octomap::KeyRay ray;
  for (const RangeReading& r : scan.readings) {
    const double a = pose.theta + r.bearing;
    const bool hit = r.hit && r.range <= options_.max_range;
    const double len = hit ? std::max(0.0, r.range) : options_.max_range;
    const octomap::point3d end(float(pose.x + len * std::cos(a)), float(pose.y + len * std::sin(a)), z);
    // computeRayKeys excludes the end voxel: for a hit it becomes occupied, for a miss free.
    if (tree.computeRayKeys(origin, end, ray)) free_keys.insert(ray.begin(), ray.end());
    octomap::OcTreeKey end_key;
    if (tree.coordToKeyChecked(end, end_key)) {
      if (hit) {
        occupied_keys.insert(end_key);
      } else {
        free_keys.insert(end_key);
      }
    }
    ++impl_->stats.beams;
  }
  ++impl_->stats.scans;
  for (const auto& k : free_keys)
    if (!occupied_keys.count(k)) tree.updateNode(k, false);
  for (const auto& k : occupied_keys) tree.updateNode(k, true);
}

void OccupancyMap::MarkTraversed(const Eigen::Vector2d& p, double radius) {
  octomap::OcTree& tree = impl_->tree;
  const double res = options_.resolution;
  const float free_log_odds = tree.getClampingThresMinLog();
  const float z = float(options_.sensor_height);
  // Voxel centres lie at (k + 0.5) * res.
  const int k0x = int(std::floor((p.x() - radius) / res)), k1x = int(std::floor((p.x() + radius) / res));
  const int k0y = int(std::floor((p.y() - radius) / res)), k1y = int(std::floor((p.y() + radius) / res));
  for (int ky = k0y; ky <= k1y; ++ky) {
    for (int kx = k0x; kx <= k1x; ++kx) {
      const double cx = (kx + 0.5) * res, cy = (ky + 0.5) * res;
      if (std::hypot(cx - p.x(), cy - p.y()) > radius) continue;
      octomap::OcTreeKey key;
      if (!tree.coordToKeyChecked(octomap::point3d(float(cx), float(cy), z), key)) continue;
      tree.setNodeValue(key, free_log_odds);
    }
  }
}

void OccupancyMap::MarkContact(const Eigen::Vector2d& p) {
  octomap::OcTree& tree = impl_->tree;
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(octomap::point3d(float(p.x()), float(p.y()), float(options_.sensor_height)), key)) return;
  tree.updateNode(key, tree.getClampingThresMaxLog());  // creates the node if it is unknown
  tree.setNodeValue(key, tree.getClampingThresMaxLog());
}

OccupancyGrid2D OccupancyMap::Project(const ProjectionOptions& o) const {
  const octomap::OcTree& tree = impl_->tree;
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  GridGeometry g;
  g.resolution = o.resolution;
  if (tree.getNumLeafNodes() == 0) {
    g.width = g.height = 1;
    return ProjectOnto(g, o.z_min, o.z_max);
  }
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  // Snap the window to multiples of the resolution, so that maps of one run line up.
  g.origin_x = std::floor((x0 - o.margin) / o.resolution) * o.resolution;
  g.origin_y = std::floor((y0 - o.margin) / o.resolution) * o.resolution;
  g.width = std::max(1, int(std::ceil((x1 + o.margin - g.origin_x) / o.resolution)));
  g.height = std::max(1, int(std::ceil((y1 + o.margin - g.origin_y) / o.resolution)));
  return ProjectOnto(g, o.z_min, o.z_max);
}

OccupancyGrid2D OccupancyMap::ProjectOnto(const GridGeometry& g, double z_min, double z_max) const {
  const octomap::OcTree& tree = impl_->tree;
  OccupancyGrid2D out;
  out.geometry = g;
  out.cells.assign(g.size(), CellState::kUnknown);
  if (tree.getNumLeafNodes() == 0) return out;
  const double eps = 1e-6;
  const octomap::point3d lo(float(g.origin_x), float(g.origin_y), float(z_min));
  const octomap::point3d hi(float(g.x_max() - eps), float(g.y_max() - eps), float(z_max - eps));
  std::vector<uint8_t> occupied(g.size(), 0);
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    const double s = it.getSize(), cx = it.getX(), cy = it.getY();
    const bool occ = tree.isNodeOccupied(*it);
    // Occupied: every cell the leaf's square overlaps (conservative for planning);
    // free: every cell whose centre lies in the leaf's square.
    int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
    if (occ) {
      g.CellOf(cx - 0.5 * s + eps, cy - 0.5 * s + eps, &c0, &r0);
      g.CellOf(cx + 0.5 * s - eps, cy + 0.5 * s - eps, &c1, &r1);
    } else {
      c0 = int(std::ceil((cx - 0.5 * s - g.origin_x) / g.resolution - 0.5));
      r0 = int(std::ceil((cy - 0.5 * s - g.origin_y) / g.resolution - 0.5));
      c1 = int(std::ceil((cx + 0.5 * s - g.origin_x) / g.resolution - 0.5)) - 1;
      r1 = int(std::ceil((cy + 0.5 * s - g.origin_y) / g.resolution - 0.5)) - 1;
    }
    c0 = std::max(c0, 0);
    r0 = std::max(r0, 0);
    c1 = std::min(c1, g.width - 1);
    r1 = std::min(r1, g.height - 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const size_t i = g.Index(c, r);
        if (occ) {
          occupied[i] = 1;
          out.cells[i] = CellState::kOccupied;
        } else if (!occupied[i]) {
          out.cells[i] = CellState::kFree;
        }
      }
    }
  }
  return out;
}

double OccupancyMap::Probability(double x, double y, double z) const {
  const octomap::OcTreeNode* n = impl_->tree.search(x, y, z);
  return n ? n->getOccupancy() : -1.0;
}

OccupancyMapStats OccupancyMap::Stats() const {
  OccupancyMapStats s = impl_->stats;
  const octomap::OcTree& tree = impl_->tree;
  s.leaves = tree.getNumLeafNodes();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) {
      ++s.occupied_leaves;
    } else {
      ++s.free_leaves;
    }
  }
  return s;
}

std::string OccupancyMap::EncodeBinary() const {
  std::ostringstream os(std::ios::binary);
  impl_->tree.writeBinaryConst(os);
  return os.str();
}

void OccupancyMap::SaveBinary(const std::string& path) const { io::WriteFileAtomic(path, EncodeBinary()); }

}  // namespace meander::occupancy
