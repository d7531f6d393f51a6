#pragma once
// Exact ray traversal of a floor plan's grid (Amanatides & Woo 1987, "A fast voxel traversal
// algorithm"): the ray visits every cell it passes through, in order, and each cell comes with
// the exact ray parameters [t_enter, t_exit) at which the ray crosses the cell's boundaries — no
// sampled steps, so a wall face is hit at its true distance (issue 2: "ray casts hit exact cell
// boundaries"). Used by the range sensors, the panoramic renderer and anyone who needs a ray cast
// against the truth (world side only).
//
// Every boundary crossing is computed from the ray's origin and the boundary's index
// (t = (origin_x + k*res - ox) / dx), never by adding up increments, so the error does not grow
// with the distance travelled.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

class GridRayTraversal {
 public:
  // A ray from (ox, oy) along (dx, dy) (need not be unit; t is then in units of its length), up
  // to parameter t_max. When the origin lies outside the grid the ray is clipped to it.
  GridRayTraversal(const GridGeometry& grid, double ox, double oy, double dx, double dy, double t_max)
      : width_(grid.width), height_(grid.height), t_max_(t_max), ox_(ox), oy_(oy) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    res_ = grid.resolution;
    inv_res_ = 1.0 / grid.resolution;
    gx0_ = grid.origin_x;
    gy0_ = grid.origin_y;
    step_x_ = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0);
    step_y_ = dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0);
    // A direction component of zero never crosses a boundary: its next crossing is +inf, made
    // branch-free by a zero inverse plus an infinite offset.
    inv_dx_ = step_x_ != 0 ? 1.0 / dx : 0.0;
    inv_dy_ = step_y_ != 0 ? 1.0 / dy : 0.0;
    add_x_ = step_x_ != 0 ? 0.0 : kInf;
    add_y_ = step_y_ != 0 ? 0.0 : kInf;
    // Boundary k in x lies at origin_x + k*res; the next one ahead of cell col is col + (dx > 0).
    far_x_ = step_x_ > 0 ? 1 : 0;
    far_y_ = step_y_ > 0 ? 1 : 0;
    // Clip [0, t_max] to the grid's box (slab method).
    double t0 = 0.0, t1 = t_max;
    if (grid.width <= 0 || grid.height <= 0 || !Clip(ox, dx, grid.origin_x, grid.x_max(), &t0, &t1) ||
        !Clip(oy, dy, grid.origin_y, grid.y_max(), &t0, &t1)) {
      valid_ = false;
      return;
    }
    const double px = ox + t0 * dx, py = oy + t0 * dy;
    col_ = std::clamp(static_cast<int>(std::floor((px - grid.origin_x) * inv_res_)), 0, grid.width - 1);
    row_ = std::clamp(static_cast<int>(std::floor((py - grid.origin_y) * inv_res_)), 0, grid.height - 1);
    t_enter_ = t0;
    UpdateNext();
    valid_ = t_enter_ <= t_max_;
  }

  // False once the ray has left the grid or passed t_max.
  bool valid() const { return valid_; }
  int col() const { return col_; }
  int row() const { return row_; }
  size_t index() const { return size_t(row_) * size_t(width_) + size_t(col_); }
  double t_enter() const { return t_enter_; }
  // Where the ray leaves the current cell (may exceed t_max).
  double t_exit() const { return std::min(t_next_x_, t_next_y_); }

  // Advances to the next cell along the ray. On a tie (the ray passes exactly through a corner)
  // x steps first; the diagonal neighbour is visited on the next call. Written without
  // data-dependent branches (selects instead): the x-or-y choice is unpredictable for oblique
  // rays, and this loop is the renderer's inner loop.
  void Next() {
    const bool along_x = t_next_x_ <= t_next_y_;
    t_enter_ = along_x ? t_next_x_ : t_next_y_;
    col_ += along_x ? step_x_ : 0;
    row_ += along_x ? 0 : step_y_;
    UpdateNext();
    valid_ = static_cast<unsigned>(col_) < static_cast<unsigned>(width_) &&
             static_cast<unsigned>(row_) < static_cast<unsigned>(height_) && t_enter_ <= t_max_;
  }

  // Jumps forward to parameter t (> t_enter) along direction (dx, dy) (the constructor's),
  // skipping the cells in between. For empty-space skipping: the caller guarantees that the
  // skipped cells do not matter.
  void SkipTo(double t, double dx, double dy) {
    const double gx = (ox_ + t * dx - gx0_) * inv_res_, gy = (oy_ + t * dy - gy0_) * inv_res_;
    if (!(t <= t_max_ && gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_)) {
      valid_ = false;
      return;
    }
    // Non-negative here, so truncation is floor. (The cell may be off by one at a boundary;
    // the caller only skips into empty space, where that cannot change what is seen.)
    col_ = std::min(static_cast<int>(gx), width_ - 1);
    row_ = std::min(static_cast<int>(gy), height_ - 1);
    t_enter_ = t;
    UpdateNext();
  }

 private:
  static bool Clip(double o, double d, double lo, double hi, double* t0, double* t1) {
    if (d == 0.0) return o >= lo && o < hi;
    double a = (lo - o) / d, b = (hi - o) / d;
    if (a > b) std::swap(a, b);
    *t0 = std::max(*t0, a);
    *t1 = std::min(*t1, b);
    return *t0 <= *t1;
  }
  void UpdateNext() {
    t_next_x_ = (gx0_ + (col_ + far_x_) * res_ - ox_) * inv_dx_ + add_x_;
    t_next_y_ = (gy0_ + (row_ + far_y_) * res_ - oy_) * inv_dy_ + add_y_;
  }

  int width_, height_;
  double t_max_, ox_, oy_;
  double res_ = 1.0, inv_res_ = 1.0, gx0_ = 0.0, gy0_ = 0.0;
  double inv_dx_ = 0.0, inv_dy_ = 0.0, add_x_ = 0.0, add_y_ = 0.0;
  int step_x_ = 0, step_y_ = 0, far_x_ = 0, far_y_ = 0;
  int col_ = 0, row_ = 0;
  double t_enter_ = 0.0, t_next_x_ = 0.0, t_next_y_ = 0.0;
  bool valid_ = true;
};

// Result of a ray cast: the first blocking cell and the distance at which the ray enters it.
struct RayHit {
  bool hit = false;
  double distance = 0.0;  // [m] from the origin to the blocking cell's boundary; 0 if the origin's cell blocks
  int col = -1, row = -1;
};

// Casts a ray from `origin` at world angle `angle` [rad] up to `max_range` [m]; `blocks(cell_index)`
// says whether a cell stops the ray. A miss (nothing within max_range, or the ray leaves the
// grid) has hit = false.
template <class BlocksFn>
RayHit CastRay(const GridGeometry& grid, const Eigen::Vector2d& origin, double angle, double max_range,
               BlocksFn&& blocks) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  GridRayTraversal ray(grid, origin.x(), origin.y(), dx, dy, max_range);
  for (; ray.valid(); ray.Next()) {
    if (blocks(ray.index())) return {true, ray.t_enter(), ray.col(), ray.row()};
  }
  return {};
}

// The common casts against a plan: a horizontal ray at height z (range sensors: what a beam at
// that height meets, e.g. a table leg but not its top), and a ray against everything that reaches
// below z (what a body of height z collides with).
RayHit CastRayAtHeight(const FloorPlan& plan, const Eigen::Vector2d& origin, double angle, double max_range,
                       double z);
RayHit CastRayBelow(const FloorPlan& plan, const Eigen::Vector2d& origin, double angle, double max_range,
                    double z);

}  // namespace meander::world
