#include "meander/world/ros_map_yaml.hpp"

#include <cmath>
#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/world/plan_validation.hpp"
#include "plan_yaml.hpp"
#include "raster_image.hpp"

namespace meander::world {

CellClass ClassifyNav2Pixel(MapMode mode, bool negate, double occupied_thresh, double free_thresh, double shade,
                            double shade_with_alpha, double alpha) {
  switch (mode) {
    case MapMode::kTrinary: {
      const double occ = negate ? shade_with_alpha : 1.0 - shade_with_alpha;
      if (occupied_thresh < occ) return CellClass::kOccupied;
      if (occ < free_thresh) return CellClass::kFree;
      return CellClass::kUnknown;
    }
    case MapMode::kScale: {
      if (alpha < 1.0) return CellClass::kUnknown;
      const double occ = negate ? shade : 1.0 - shade;
      if (occupied_thresh < occ) return CellClass::kOccupied;
      if (occ < free_thresh) return CellClass::kFree;
      return CellClass::kUnknown;
    }
    case MapMode::kRaw: {
      const double v = std::round(shade * 255.0);
      if (v > 100.0) return CellClass::kUnknown;
      if (occupied_thresh < v / 100.0) return CellClass::kOccupied;
      if (v / 100.0 < free_thresh) return CellClass::kFree;
      return CellClass::kUnknown;
    }
  }
  return CellClass::kUnknown;
}

FloorPlan LoadRosMapYaml(const std::string& path, const PlanImportOptions& options) {
  const YAML::Node doc = internal::LoadYamlFile(path);
  std::vector<std::string> allowed = {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
                                      "mode"};
  for (const auto& k : internal::ExtensionKeys()) allowed.push_back(k);
  internal::StrictMap m(doc, path, "", allowed);

  const std::string image = m.String("image");
  if (image.empty()) throw InputError(path, "image", "empty image path");
  const double resolution = m.Double("resolution", -1e9, 1e9);
  if (!(resolution > 0.0) || resolution > 10.0)
    throw InputError(path, "resolution", std::to_string(resolution) + " is out of range; allowed (0, 10] m per pixel");
  const std::vector<double> origin = m.Numbers("origin", 3, -1e6, 1e6);
  if (std::abs(origin[2]) > 1e-9)
    throw InputError(path, "origin[2]", "rotated maps are not supported; allowed yaw 0");
  if (!m.Has("negate")) throw InputError(path, "negate", "missing required key (0 or 1, as nav2 requires)");
  const bool negate = *m.OptBool01("negate");
  const double occ_th = m.Double("occupied_thresh", 0.0, 1.0);
  const double free_th = m.Double("free_thresh", 0.0, 1.0);
  if (!(free_th < occ_th))
    throw InputError(path, "free_thresh", "must be smaller than occupied_thresh; allowed [0, occupied_thresh)");
  MapMode mode = MapMode::kTrinary;
  if (auto s = m.OptString("mode")) {
    if (*s == "trinary") mode = MapMode::kTrinary;
    else if (*s == "scale") mode = MapMode::kScale;
    else if (*s == "raw") mode = MapMode::kRaw;
    else throw InputError(path, "mode", "'" + *s + "' is not a map mode; allowed: trinary, scale, raw");
  }
  internal::PlanExtensions ext = internal::ReadExtensions(m, options.wall_height);
  m.RejectUnknownKeys();

  std::filesystem::path image_path(image);
  if (image_path.is_relative()) image_path = std::filesystem::path(path).parent_path() / image_path;
  internal::RasterImage img;
  try {
    img = internal::ReadRasterImage(image_path.string());
  } catch (const InputError& e) {
    throw InputError(path, "image", e.what());
  }

  FloorPlan plan;
  plan.source = path;
  plan.name = std::filesystem::path(path).stem().string();
  plan.grid = {img.width, img.height, resolution, origin[0], origin[1]};
  plan.cells.resize(plan.grid.size());
  for (int r = 0; r < img.height; ++r) {
    const int grid_row = img.height - 1 - r;  // image row 0 is the map's top
    for (int c = 0; c < img.width; ++c) {
      const float* px = img.Pixel(c, r);
      double sum = 0.0;
      for (int k = 0; k < img.colour_channels; ++k) sum += px[k];
      const double shade = sum / img.colour_channels;
      const double alpha = img.has_alpha ? px[img.colour_channels] : 1.0;
      // nav2 averages R, G, B (grey counted three times, which is the same mean) and alpha.
      const double shade_a = img.has_alpha ? (shade * 3.0 + alpha) / 4.0 : shade;
      plan.cells[plan.grid.Index(c, grid_row)] = ClassifyNav2Pixel(mode, negate, occ_th, free_th, shade, shade_a, alpha);
    }
  }
  plan.wall_height = ext.wall_height;
  RequireFreeSpace(plan, path, "image");
  internal::ApplyExtensions(plan, std::move(ext), path, options.dock_clearance, options.robot_height);
  return plan;
}

}  // namespace meander::world
