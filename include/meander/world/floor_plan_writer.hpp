#pragma once
// Writes any FloorPlan as a ROS map_server map (YAML + image, nav2 trinary convention: free 254,
// occupied 0, unknown 205, free_thresh 0.196 so that 205 stays unknown on reload) plus our extension
// keys: name, wall_height, texture, furniture (as the expanded solid pieces, so a table is written as
// its legs and top), dock. Loading the result gives the same cells, spans and dock.
// Output is deterministic (same plan, same bytes) and atomic (image first, then the YAML).

#include <string>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct PlanWriteOptions {
  std::string image_format = "png";  // "png" or "pgm" (P5)
};

// yaml_path must end in .yaml; the image goes beside it with the same stem. Returns the image path.
std::string WriteFloorPlan(const FloorPlan& plan, const std::string& yaml_path, const PlanWriteOptions& options = {});

// The YAML text alone (image name as given), for tests.
std::string FloorPlanYaml(const FloorPlan& plan, const std::string& image_name);

}  // namespace meander::world
