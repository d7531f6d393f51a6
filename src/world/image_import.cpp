#include "meander/world/image_import.hpp"

#include <filesystem>
#include <sstream>

#include "meander/core/error.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/plan_validation.hpp"
#include "raster_image.hpp"

namespace meander::world {

FloorPlan ImportPlainImage(const std::string& path, const PlanImportOptions& options) {
  if (!(options.resolution > 0.0) || options.resolution > 10.0) {
    std::ostringstream s;
    s << "a plain image plan needs --resolution in metres per pixel, allowed (0, 10]"
      << (options.resolution == 0.0 ? " (not given)" : "");
    throw InputError(path, "--resolution", s.str());
  }
  if (!(options.free_above >= 0.0 && options.free_above < 255.0))
    throw InputError(path, "--free-above", "out of range; allowed [0, 255)");
  const internal::RasterImage img = internal::ReadRasterImage(path);
  FloorPlan plan;
  plan.source = path;
  plan.name = std::filesystem::path(path).stem().string();
  plan.grid = {img.width, img.height, options.resolution, 0.0, 0.0};
  plan.wall_height = options.wall_height;
  plan.cells.resize(plan.grid.size());
  for (int r = 0; r < img.height; ++r) {
    for (int c = 0; c < img.width; ++c) {
      const float* px = img.Pixel(c, r);
      double sum = 0.0;
      for (int k = 0; k < img.colour_channels; ++k) sum += px[k];
      const double grey = 255.0 * sum / img.colour_channels;
      CellClass cls = grey > options.free_above ? CellClass::kFree : CellClass::kOccupied;
      if (img.has_alpha && px[img.colour_channels] < 1.0f) cls = CellClass::kUnknown;
      plan.cells[plan.grid.Index(c, img.height - 1 - r)] = cls;
    }
  }
  RequireFreeSpace(plan, path, "--free-above");
  RebuildSpans(plan);
  return plan;
}

}  // namespace meander::world
