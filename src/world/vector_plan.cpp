#include "meander/world/vector_plan.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/plan_validation.hpp"
#include "plan_yaml.hpp"

namespace meander::world {

void GrowWallsAroundFloor(FloorPlan& plan, double thickness) {
  const GridGeometry& g = plan.grid;
  const int k = std::max(1, static_cast<int>(std::lround(thickness / g.resolution)));
  // Separable max filter of "is free" over a (2k+1)^2 square: rows first, then columns.
  std::vector<uint8_t> near_row(g.size(), 0);
  std::vector<int> prefix(static_cast<size_t>(std::max(g.width, g.height)) + 1);
  for (int r = 0; r < g.height; ++r) {
    prefix[0] = 0;
    for (int c = 0; c < g.width; ++c) prefix[c + 1] = prefix[c] + (plan.cells[g.Index(c, r)] == CellClass::kFree);
    for (int c = 0; c < g.width; ++c) {
      const int lo = std::max(0, c - k), hi = std::min(g.width, c + k + 1);
      near_row[g.Index(c, r)] = prefix[hi] - prefix[lo] > 0;
    }
  }
  for (int c = 0; c < g.width; ++c) {
    prefix[0] = 0;
    for (int r = 0; r < g.height; ++r) prefix[r + 1] = prefix[r] + near_row[g.Index(c, r)];
    for (int r = 0; r < g.height; ++r) {
      const int lo = std::max(0, r - k), hi = std::min(g.height, r + k + 1);
      CellClass& cell = plan.cells[g.Index(c, r)];
      if (cell != CellClass::kFree && prefix[hi] - prefix[lo] > 0) cell = CellClass::kOccupied;
    }
  }
}

namespace {

struct Shape {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;
};

Shape ReadShape(const YAML::Node& n, const std::string& file, const std::string& field, bool name_required) {
  internal::StrictMap m(n, file, field, {"name", "rect", "polygon"});
  Shape s;
  if (name_required || m.Has("name")) s.name = m.String("name");
  if (m.Has("rect") == m.Has("polygon"))
    throw InputError(file, field, "give exactly one of rect: [x_min, y_min, x_max, y_max] or polygon: [[x, y], ...]");
  s.polygon = m.Has("rect") ? internal::ReadRect(m.Node("rect"), file, m.Field("rect"))
                            : internal::ReadPolygon(m.Node("polygon"), file, m.Field("polygon"));
  m.RejectUnknownKeys();
  return s;
}

std::vector<Shape> ReadShapes(internal::StrictMap& m, const std::string& key, bool name_required) {
  std::vector<Shape> out;
  if (!m.Has(key)) return out;
  YAML::Node list = m.Node(key);
  if (!list.IsSequence() || list.size() == 0) throw InputError(m.file(), key, "expected a non-empty list");
  for (size_t i = 0; i < list.size(); ++i)
    out.push_back(ReadShape(list[i], m.file(), key + "[" + std::to_string(i) + "]", name_required));
  return out;
}

}  // namespace

FloorPlan LoadVectorPlan(const std::string& path, const PlanImportOptions& options) {
  const YAML::Node doc = internal::LoadYamlFile(path);
  std::vector<std::string> allowed = {"resolution", "wall_thickness", "rooms", "doors", "walls"};
  for (const auto& k : internal::ExtensionKeys()) allowed.push_back(k);
  internal::StrictMap m(doc, path, "", allowed);

  const double res = m.OptDouble("resolution", 0.002, 0.02).value_or(options.vector_resolution);
  const double wall_t = m.OptDouble("wall_thickness", 0.02, 1.0).value_or(0.1);
  if (!m.Has("rooms")) throw InputError(path, "rooms", "missing required key (a list of room rectangles or polygons)");
  const std::vector<Shape> rooms = ReadShapes(m, "rooms", true);
  const std::vector<Shape> doors = ReadShapes(m, "doors", false);
  struct WallSeg {
    Eigen::Vector2d a, b;
    double t;
  };
  std::vector<WallSeg> walls;
  if (m.Has("walls")) {
    YAML::Node list = m.Node("walls");
    if (!list.IsSequence()) throw InputError(path, "walls", "expected a list of {from: [x, y], to: [x, y], thickness: t}");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string f = "walls[" + std::to_string(i) + "]";
      internal::StrictMap w(list[i], path, f, {"from", "to", "thickness"});
      const auto a = w.Numbers("from", 2, -1e4, 1e4), b = w.Numbers("to", 2, -1e4, 1e4);
      const double t = w.OptDouble("thickness", 0.01, 2.0).value_or(wall_t);
      w.RejectUnknownKeys();
      if (a == b) throw InputError(path, f, "from and to are the same point");
      walls.push_back({{a[0], a[1]}, {b[0], b[1]}, t});
    }
  }
  internal::PlanExtensions ext = internal::ReadExtensions(m, options.wall_height);
  m.RejectUnknownKeys();

  // Grid: the rooms' and doors' bounding box, plus the wall band and two cells, snapped to the cell size.
  Eigen::Vector2d lo = rooms[0].polygon[0], hi = lo;
  for (const auto* list : {&rooms, &doors})
    for (const Shape& s : *list)
      for (const auto& p : s.polygon) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
  const double margin = wall_t + 2 * res;
  GridGeometry g;
  g.resolution = res;
  g.origin_x = std::floor((lo.x() - margin) / res) * res;
  g.origin_y = std::floor((lo.y() - margin) / res) * res;
  g.width = static_cast<int>(std::ceil((hi.x() + margin - g.origin_x) / res));
  g.height = static_cast<int>(std::ceil((hi.y() + margin - g.origin_y) / res));
  if (double(g.width) * g.height > 2.5e7)
    throw InputError(path, "rooms", "the plan is too large for the cell size (more than 2.5e7 cells); allowed about 100 m x 100 m at 0.02 m");

  FloorPlan plan;
  plan.source = path;
  plan.name = std::filesystem::path(path).stem().string();
  plan.grid = g;
  plan.cells.assign(g.size(), CellClass::kUnknown);
  for (const Shape& s : rooms) SetCellsInPolygon(plan, s.polygon, CellClass::kFree);
  for (const Shape& s : doors) SetCellsInPolygon(plan, s.polygon, CellClass::kFree);
  GrowWallsAroundFloor(plan, wall_t);
  for (const WallSeg& w : walls) {
    const Eigen::Vector2d d = (w.b - w.a).normalized();
    const Eigen::Vector2d n(-d.y() * 0.5 * w.t, d.x() * 0.5 * w.t);
    SetCellsInPolygon(plan, {w.a + n, w.b + n, w.b - n, w.a - n}, CellClass::kOccupied);
  }
  plan.wall_height = ext.wall_height;
  RequireFreeSpace(plan, path, "rooms");
  internal::ApplyExtensions(plan, std::move(ext), path, options.dock_clearance, options.robot_height);
  return plan;
}

}  // namespace meander::world
