#pragma once
// A plain floor-plan image without a YAML (e.g. the ipa maps): each pixel is a cell of
// options.resolution metres (required, > 0), free where its grey value (mean of R, G, B, 0..255) is
// above options.free_above, otherwise occupied; a pixel with alpha < 255 is unknown. Origin (0, 0)
// at the lower-left pixel; image row 0 is the highest y.

#include <string>

#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {

FloorPlan ImportPlainImage(const std::string& image_path, const PlanImportOptions& options);

}  // namespace meander::world
