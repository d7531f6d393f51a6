#include "meander/world/houseexpo_import.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/furniture.hpp"
#include "meander/world/plan_validation.hpp"
#include "meander/world/vector_plan.hpp"

namespace meander::world {

FloorPlan ImportHouseExpo(const std::string& path, const PlanImportOptions& options) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::ReadFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, "", std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(path, "", "expected a JSON object with verts");
  for (const auto& kv : j.items()) {
    const std::string& k = kv.key();
    if (k != "verts" && k != "id" && k != "room_category" && k != "room_num" && k != "bbox")
      throw InputError(path, k, "unknown key; allowed keys: verts, id, room_category, room_num, bbox");
  }
  if (!j.contains("verts")) throw InputError(path, "verts", "missing required key (the free-space polygon)");
  const auto& verts = j["verts"];
  if (!verts.is_array() || verts.size() < 3) throw InputError(path, "verts", "expected at least 3 points [x, y]");
  std::vector<Eigen::Vector2d> poly;
  for (size_t i = 0; i < verts.size(); ++i) {
    const auto& v = verts[i];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(path, "verts[" + std::to_string(i) + "]", "expected a point [x, y] of numbers");
    const double x = v[0].get<double>(), y = v[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 1e4 || std::abs(y) > 1e4)
      throw InputError(path, "verts[" + std::to_string(i) + "]", "coordinate out of range; allowed [-1e4, 1e4] m");
    poly.emplace_back(x, y);
  }
  if (PolygonArea(poly) <= 0.0) throw InputError(path, "verts", "the polygon has zero area");

  Eigen::Vector2d lo = poly[0], hi = poly[0];
  for (const auto& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double res = options.vector_resolution, t = options.houseexpo_wall_thickness;
  const double margin = t + 2 * res;
  GridGeometry g;
  g.resolution = res;
  g.origin_x = std::floor((lo.x() - margin) / res) * res;
  g.origin_y = std::floor((lo.y() - margin) / res) * res;
  g.width = static_cast<int>(std::ceil((hi.x() + margin - g.origin_x) / res));
  g.height = static_cast<int>(std::ceil((hi.y() + margin - g.origin_y) / res));
  if (double(g.width) * g.height > 2.5e7) throw InputError(path, "verts", "the plan is too large (more than 2.5e7 cells)");

  FloorPlan plan;
  plan.source = path;
  plan.name = j.contains("id") && j["id"].is_string() ? j["id"].get<std::string>()
                                                       : std::filesystem::path(path).stem().string();
  plan.grid = g;
  plan.wall_height = options.wall_height;
  plan.cells.assign(g.size(), CellClass::kUnknown);
  SetCellsInPolygon(plan, poly, CellClass::kFree);
  GrowWallsAroundFloor(plan, t);
  RequireFreeSpace(plan, path, "verts");
  RebuildSpans(plan);
  return plan;
}

}  // namespace meander::world
