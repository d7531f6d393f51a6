#include "meander/world/floor_plan_loader.hpp"

#include <algorithm>
#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/world/houseexpo_import.hpp"
#include "meander/world/image_import.hpp"
#include "meander/world/ros_map_yaml.hpp"
#include "meander/world/vector_plan.hpp"
#include "plan_yaml.hpp"

namespace meander::world {

PlanFormat DetectPlanFormat(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") {
    const YAML::Node doc = internal::LoadYamlFile(path);
    const bool image = static_cast<bool>(doc["image"]), rooms = static_cast<bool>(doc["rooms"]);
    if (image && rooms)
      throw InputError(path, "rooms", "a plan has either image: (a ROS map) or rooms: (a vector plan), not both");
    if (image) return PlanFormat::kRosMapYaml;
    if (rooms) return PlanFormat::kVectorPlanYaml;
    throw InputError(path, "image",
                     "missing required key: a ROS map needs image: (and resolution, origin, ...), a vector plan "
                     "needs rooms:");
  }
  if (ext == ".json") return PlanFormat::kHouseExpoJson;
  static const char* kImages[] = {".png", ".pgm", ".pnm", ".ppm", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"};
  for (const char* e : kImages)
    if (ext == e) return PlanFormat::kPlainImage;
  throw InputError(path, "", "unknown plan format '" + ext +
                                 "'; allowed .yaml (ROS map or vector plan), .json (HouseExpo), or an image "
                                 "(.png, .pgm, .jpg, .bmp) with --resolution");
}

FloorPlan LoadFloorPlan(const std::string& path, const PlanImportOptions& options) {
  switch (DetectPlanFormat(path)) {
    case PlanFormat::kRosMapYaml: return LoadRosMapYaml(path, options);
    case PlanFormat::kVectorPlanYaml: return LoadVectorPlan(path, options);
    case PlanFormat::kHouseExpoJson: return ImportHouseExpo(path, options);
    case PlanFormat::kPlainImage: return ImportPlainImage(path, options);
  }
  throw InputError(path, "", "unknown plan format");
}

}  // namespace meander::world
