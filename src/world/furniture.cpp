#include "meander/world/furniture.hpp"

#include <algorithm>
#include <cmath>

#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {

std::vector<FurniturePiece> ExpandFurniture(const FurnitureItem& item) {
  if (!item.legs) return {{item.name, item.polygon, item.z_min, item.z_max}};
  Eigen::Vector2d lo = item.polygon.front(), hi = item.polygon.front();
  for (const auto& p : item.polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double s = item.legs->size, in = item.legs->inset;
  // Legs at the bounding box's corners (exact for the rectangles that tables and chairs are).
  const Eigen::Vector2d a(lo.x() + in, lo.y() + in), b(hi.x() - in - s, hi.y() - in - s);
  const Eigen::Vector2d corners[4] = {a, {b.x(), a.y()}, b, {a.x(), b.y()}};
  std::vector<FurniturePiece> pieces;
  for (int i = 0; i < 4; ++i)
    pieces.push_back({item.name + "/leg" + std::to_string(i + 1),
                      RectanglePolygon(corners[i], corners[i] + Eigen::Vector2d(s, s)), 0.0, item.z_min});
  pieces.push_back({item.name + "/top", item.polygon, item.z_min, item.z_max});
  return pieces;
}

double PolygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(a);
}

}  // namespace meander::world
