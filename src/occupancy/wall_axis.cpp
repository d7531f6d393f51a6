#include "meander/occupancy/wall_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "meander/core/angles.hpp"

namespace meander::occupancy {

namespace {

// Into [0, pi/2).
double FoldQuarter(double a) {
  a = std::fmod(a, 0.5 * kPi);
  if (a < 0) a += 0.5 * kPi;
  return a;
}

}  // namespace

std::optional<double> DominantWallDirection(const occupancy::GridGeometry& g, const std::vector<uint8_t>& blocked,
                                            const WallAxisOptions& options) {
  // The wall faces: free cells with a blocked 4-neighbour, relative to the grid's centre.
  const Eigen::Vector2d centre(g.origin_x + 0.5 * g.width * g.resolution, g.origin_y + 0.5 * g.height * g.resolution);
  std::vector<Eigen::Vector2d> faces;
  for (int r = 1; r + 1 < g.height; ++r)
    for (int c = 1; c + 1 < g.width; ++c) {
      if (blocked[g.Index(c, r)]) continue;
      if (!blocked[g.Index(c + 1, r)] && !blocked[g.Index(c - 1, r)] && !blocked[g.Index(c, r + 1)] &&
          !blocked[g.Index(c, r - 1)])
        continue;
      faces.push_back(g.CellCenter(c, r) - centre);
    }
  if (faces.size() < 2) return std::nullopt;
  // How closely the faces pile up across direction a: over both normals, the sum over all pairs
  // of faces of max(0, 1 - |their distance along the normal| / width), a triangular kernel.
  // Sorted projections and a sliding window give it exactly, without bins, whose phase against
  // the cell centres would favour some directions over others.
  std::vector<double> d;
  auto sharpness = [&](double a, double width, size_t stride) {
    double total = 0.0;
    for (const Eigen::Vector2d& normal : {Eigen::Vector2d(-std::sin(a), std::cos(a)), Eigen::Vector2d(std::cos(a), std::sin(a))}) {
      d.clear();
      for (size_t i = 0; i < faces.size(); i += stride) d.push_back(faces[i].dot(normal));
      std::sort(d.begin(), d.end());
      // For each face, the faces after it within the width: count - (their sum - count d_i) / width.
      double window_sum = 0.0;
      size_t end = 0;
      for (size_t i = 0; i < d.size(); ++i) {
        if (end < i + 1) end = i + 1, window_sum = 0.0;
        while (end < d.size() && d[end] - d[i] < width) window_sum += d[end++];
        const double count = double(end - i - 1);
        total += count - (window_sum - count * d[i]) / width;
        if (end > i + 1) window_sum -= d[i + 1];
      }
    }
    return total;
  };
  // Coarse to fine: the whole quarter turn with a wide kernel on at most coarse_faces faces,
  // then ever smaller steps and kernels round the best. The grid's own axes are candidates of
  // the last stage when they lie near (most maps are drawn in them, and steps only come near).
  // Ties keep the first: deterministic.
  const size_t stride = std::max<size_t>(1, faces.size() / size_t(std::max(1, options.coarse_faces)));
  const int coarse_steps = int(std::round(0.5 * kPi / options.coarse_step));
  double best = 0.0, best_score = -1.0, sum = 0.0;
  for (int k = 0; k < coarse_steps; ++k) {
    const double a = k * options.coarse_step, s = sharpness(a, options.coarse_width, stride);
    sum += s;
    if (s > best_score) best_score = s, best = a;
  }
  // A plan of round rooms or walls in every direction has no dominant direction.
  if (best_score < options.min_prominence * sum / coarse_steps) return std::nullopt;
  double step = options.coarse_step;
  for (const double width : {4.0 * g.resolution, 2.0 * g.resolution}) {
    const double from = best, next = step / 10.0;
    best_score = -1.0;
    for (int k = -10; k <= 10; ++k)
      if (const double a = from + k * next, s = sharpness(a, width, 1); s > best_score) best_score = s, best = a;
    step = next;
  }
  for (const double grid_axis : {0.0, 0.5 * kPi})
    if (std::abs(AngleDiff(best, grid_axis)) <= 10.0 * step)
      if (sharpness(grid_axis, 2.0 * g.resolution, 1) >= best_score) best = grid_axis;
  return FoldQuarter(best);
}

}  // namespace meander::eval
