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
      : grid_(&grid), ox_(ox), oy_(oy), t_max_(t_max) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    inv_dx_ = dx != 0.0 ? 1.0 / dx : kInf;
    inv_res_ = 1.0 / grid.resolution;
    inv_dy_ = dy != 0.0 ? 1.0 / dy : kInf;
    step_x_ = dx > 0.0 ? 1 : (dx < 0.0 ? -1 : 0);
    step_y_ = dy > 0.0 ? 1 : (dy < 0.0 ? -1 : 0);
    // Clip [0, t_max] to the grid's box (slab method).
    double t0 = 0.0, t1 = t_max;
    if (!Clip(ox, dx, grid.origin_x, grid.x_max(), &t0, &t1) || !Clip(oy, dy, grid.origin_y, grid.y_max(), &t0, &t1) ||
        grid.width <= 0 || grid.height <= 0) {
      valid_ = false;
      return;
    }
    const double px = ox + t0 * dx, py = oy + t0 * dy;
    col_ = std::clamp(static_cast<int>(std::floor((px - grid.origin_x) / grid.resolution)), 0, grid.width - 1);
    row_ = std::clamp(static_cast<int>(std::floor((py - grid.origin_y) / grid.resolution)), 0, grid.height - 1);
    t_enter_ = t0;
    UpdateNextX();
    UpdateNextY();
    valid_ = t_enter_ <= t_max_;
  }

  // False once the ray has left the grid or passed t_max.
  bool valid() const { return valid_; }
  int col() const { return col_; }
  int row() const { return row_; }
  size_t index() const { return size_t(row_) * grid_->width + col_; }
  double t_enter() const { return t_enter_; }
  // Where the ray leaves the current cell (may exceed t_max).
  double t_exit() const { return std::min(t_next_x_, t_next_y_); }

  // Advances to the next cell along the ray. On a tie (the ray passes exactly through a corner)
  // x steps first; the diagonal neighbour is visited on the next call.
  void Next() {
    if (t_next_x_ <= t_next_y_) {
      t_enter_ = t_next_x_;
      col_ += step_x_;
      if (col_ < 0 || col_ >= grid_->width) valid_ = false;
      UpdateNextX();
    } else {
      t_enter_ = t_next_y_;
      row_ += step_y_;
      if (row_ < 0 || row_ >= grid_->height) valid_ = false;
      UpdateNextY();
    }
    if (t_enter_ > t_max_) valid_ = false;
  }

  // Jumps forward to parameter t (> t_enter), skipping the cells in between. For empty-space
  // skipping: the caller guarantees that the skipped cells do not matter.
  void SkipTo(double t, double dx, double dy) {
    if (t > t_max_) {
      valid_ = false;
      return;
    }
    const double px = ox_ + t * dx, py = oy_ + t * dy;
    const double gx = (px - grid_->origin_x) * inv_res_, gy = (py - grid_->origin_y) * inv_res_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < grid_->width && gy < grid_->height)) {
      valid_ = false;
      return;
    }
    // Non-negative here, so truncation is floor. (The cell may be off by one at a boundary;
    // the caller only skips into empty space, where that cannot change what is seen.)
    col_ = std::min(static_cast<int>(gx), grid_->width - 1);
    row_ = std::min(static_cast<int>(gy), grid_->height - 1);
    t_enter_ = t;
    UpdateNextX();
    UpdateNextY();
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
  void UpdateNextX() {
    t_next_x_ = step_x_ == 0 ? std::numeric_limits<double>::infinity()
                             : (grid_->origin_x + (col_ + (step_x_ > 0)) * grid_->resolution - ox_) * inv_dx_;
  }
  void UpdateNextY() {
    t_next_y_ = step_y_ == 0 ? std::numeric_limits<double>::infinity()
                             : (grid_->origin_y + (row_ + (step_y_ > 0)) * grid_->resolution - oy_) * inv_dy_;
  }

  const GridGeometry* grid_;
  double ox_, oy_, t_max_;
  double inv_dx_ = 0.0, inv_dy_ = 0.0, inv_res_ = 1.0;
  int step_x_ = 0, step_y_ = 0;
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
