#include "meander/planner/footprint_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/occupancy/distance_transform.hpp"

namespace meander::planner {

FootprintChecker::FootprintChecker(const occupancy::OccupancyGrid2D& belief, double radius)
    : geometry_(belief.geometry), radius_(radius) {
  blocked_.resize(belief.cells.size());
  for (size_t i = 0; i < blocked_.size(); ++i) blocked_[i] = belief.cells[i] != occupancy::CellState::kFree;
  clearance_ = occupancy::DistanceToMask(geometry_, blocked_);
  // Beyond the grid everything is unknown: the border cells' distance to "outside" bounds it too.
  const double diag = std::sqrt(2.0) * geometry_.resolution;
  for (int r = 0; r < geometry_.height; ++r) {
    for (int c = 0; c < geometry_.width; ++c) {
      const double to_edge =
          geometry_.resolution * (0.5 + std::min({c, r, geometry_.width - 1 - c, geometry_.height - 1 - r}));
      float& v = clearance_[geometry_.Index(c, r)];
      v = float(std::max(0.0, std::min(double(v), to_edge) - diag));
    }
  }
}

double FootprintChecker::Clearance(const Eigen::Vector2d& p) const {
  int c = 0, r = 0;
  geometry_.CellOf(p.x(), p.y(), &c, &r);
  if (!geometry_.Contains(c, r)) return 0.0;
  return clearance_[geometry_.Index(c, r)];
}

bool FootprintChecker::IsSegmentValid(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin) const {
  // Validity is a property of cells, so the segment is checked on every cell it passes through
  // (Amanatides & Woo traversal). Unlike point samples this is consistent under subdivision: a
  // piece of a valid segment is valid, which OMPL's path simplifier relies on.
  const auto& g = geometry_;
  const float need = float(radius_ + margin);
  auto ok = [&](int c, int r) { return g.Contains(c, r) && clearance_[g.Index(c, r)] >= need; };
  int c = 0, r = 0, cb = 0, rb = 0;
  g.CellOf(a.x(), a.y(), &c, &r);
  g.CellOf(b.x(), b.y(), &cb, &rb);
  if (!ok(c, r) || !ok(cb, rb)) return false;
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  auto first_t = [&](double p0, double d, int cell, int step, double origin) {
    if (step == 0) return inf;
    const double boundary = origin + (cell + (step > 0 ? 1 : 0)) * g.resolution;
    return (boundary - p0) / d;
  };
  double tx = first_t(a.x(), dx, c, sx, g.origin_x), ty = first_t(a.y(), dy, r, sy, g.origin_y);
  const double ddx = sx ? g.resolution / std::abs(dx) : inf, ddy = sy ? g.resolution / std::abs(dy) : inf;
  const int max_steps = std::abs(cb - c) + std::abs(rb - r) + 2;
  for (int i = 0; i < max_steps && (c != cb || r != rb); ++i) {
    if (std::abs(tx - ty) < 1e-12) {
      // Through a corner: both side cells touch the line's neighbourhood; require them too.
      if (!ok(c + sx, r) || !ok(c, r + sy)) return false;
      c += sx;
      r += sy;
      tx += ddx;
      ty += ddy;
    } else if (tx < ty) {
      c += sx;
      tx += ddx;
    } else {
      r += sy;
      ty += ddy;
    }
    if (!ok(c, r)) return false;
  }
  return true;
}

}  // namespace meander::planner

namespace meander::planner {

bool FootprintChecker::IsValidExact(const Eigen::Vector2d& p, double margin) const {
  const double rad = radius_ + margin;
  const auto& g = geometry_;
  int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
  g.CellOf(p.x() - rad, p.y() - rad, &c0, &r0);
  g.CellOf(p.x() + rad, p.y() + rad, &c1, &r1);
  if (!g.Contains(c0, r0) || !g.Contains(c1, r1)) return false;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (!blocked_[g.Index(c, r)]) continue;
      const Eigen::Vector2d lo(g.origin_x + c * g.resolution, g.origin_y + r * g.resolution);
      const Eigen::Vector2d hi = lo + Eigen::Vector2d(g.resolution, g.resolution);
      if ((p.cwiseMax(lo).cwiseMin(hi) - p).norm() < rad) return false;
    }
  }
  return true;
}

bool FootprintChecker::IsSegmentValidExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                           double margin) const {
  const double len = (b - a).norm();
  const int n = std::max(1, int(std::ceil(len / (0.25 * geometry_.resolution))));
  for (int i = 0; i <= n; ++i)
    if (!IsValidExact(a + (b - a) * (double(i) / n), margin)) return false;
  return true;
}

}  // namespace meander::planner
