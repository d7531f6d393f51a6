#include "meander/world/floor_plan_writer.hpp"

#include <charconv>
#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/io/image_io.hpp"

namespace meander::world {
namespace {

// Shortest text that reads back as the same double (so a reload reproduces the geometry exactly).
std::string Num(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

uint8_t PixelOf(CellClass c) {
  switch (c) {
    case CellClass::kFree: return 254;
    case CellClass::kOccupied: return 0;
    case CellClass::kUnknown: return 205;
  }
  return 205;
}

}  // namespace

std::string FloorPlanYaml(const FloorPlan& plan, const std::string& image_name) {
  std::string y;
  y += "# meander floor plan: ROS map_server convention plus meander's extension keys (docs/FLOORPLANS.md)\n";
  y += "image: " + Quote(image_name) + "\n";
  y += "mode: trinary\n";
  y += "resolution: " + Num(plan.grid.resolution) + "\n";
  y += "origin: [" + Num(plan.grid.origin_x) + ", " + Num(plan.grid.origin_y) + ", 0]\n";
  y += "negate: 0\n";
  y += "occupied_thresh: 0.65\n";
  y += "free_thresh: 0.196\n";
  if (!plan.name.empty()) y += "name: " + Quote(plan.name) + "\n";
  y += "wall_height: " + Num(plan.wall_height) + "\n";
  y += "texture: {seed: " + std::to_string(plan.texture.seed) + ", kind: " + plan.texture.kind +
       ", scale: " + Num(plan.texture.scale) + ", contrast: " + Num(plan.texture.contrast) + "}\n";
  if (!plan.furniture.empty()) {
    y += "furniture:\n";
    for (const FurniturePiece& p : plan.furniture) {
      y += "  - name: " + Quote(p.name) + "\n    polygon: [";
      for (size_t i = 0; i < p.polygon.size(); ++i)
        y += (i ? ", [" : "[") + Num(p.polygon[i].x()) + ", " + Num(p.polygon[i].y()) + "]";
      y += "]\n    z: [" + Num(p.z_min) + ", " + Num(p.z_max) + "]\n";
    }
  }
  if (plan.dock) y += "dock: [" + Num(plan.dock->x) + ", " + Num(plan.dock->y) + ", " + Num(plan.dock->theta) + "]\n";
  return y;
}

std::string WriteFloorPlan(const FloorPlan& plan, const std::string& yaml_path, const PlanWriteOptions& options) {
  const std::filesystem::path yp(yaml_path);
  if (yp.extension() != ".yaml") throw InputError(yaml_path, "--out", "the plan file must end in .yaml");
  if (options.image_format != "png" && options.image_format != "pgm")
    throw InputError(yaml_path, "--format", "'" + options.image_format + "' is not an image format; allowed png, pgm");
  const std::string image_name = yp.stem().string() + "." + options.image_format;
  const std::string image_path = (yp.parent_path() / image_name).string();
  const GridGeometry& g = plan.grid;
  io::GrayImage img{g.width, g.height, std::vector<uint8_t>(g.size())};
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      img.pixels[size_t(g.height - 1 - r) * g.width + c] = PixelOf(plan.cells[g.Index(c, r)]);
  if (options.image_format == "png") {
    io::WriteGrayPng(img, image_path);
  } else {
    std::string pgm = "P5\n# meander floor plan\n" + std::to_string(g.width) + " " + std::to_string(g.height) + "\n255\n";
    pgm.append(reinterpret_cast<const char*>(img.pixels.data()), img.pixels.size());
    io::WriteFileAtomic(image_path, pgm);
  }
  io::WriteFileAtomic(yaml_path, FloorPlanYaml(plan, image_name));
  return image_path;
}

}  // namespace meander::world
