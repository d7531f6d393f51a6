#pragma once
// The one entry point for floor plans: any file a user may give as PLAN (DESIGN.md §4).
//
//   *.yaml / *.yml  with `image:`  → a ROS map_server map (nav2 semantics) + our extension keys
//                   with `rooms:`  → one of our vector plans (docs/FLOORPLANS.md), rasterised
//   *.json                          → a HouseExpo plan (free-space polygon in metres), rasterised
//   *.png, *.pgm, *.jpg, *.bmp ...  → a plain image: free where grey > free_above, at `resolution`
//
// Every path throws InputError(file, field, problem incl. allowed range) on bad input and never
// returns a plan without free space.

#include <string>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct PlanImportOptions {
  // Plain images only (a ROS YAML carries its own): metres per pixel; 0 = not given (an error for images).
  double resolution = 0.0;
  // Plain images: a pixel is free when its grey value is above this, otherwise occupied (the ipa maps: 250).
  double free_above = 250.0;
  // Cell size for vector plans (ours, HouseExpo): fine enough for centimetre range sensing (issue 2: ≤ 0.02 m).
  double vector_resolution = 0.02;
  // Wall height of plans that set none (no wall_height key, HouseExpo, plain images) [m] (DESIGN.md §4: 2.5).
  double wall_height = 2.5;
  // HouseExpo: thickness of the wall band drawn around the free-space polygon [m].
  double houseexpo_wall_thickness = 0.1;
  // Dock check: the robot's radius and height (paper §5.1: 0.33 m diameter, 0.1 m high).
  double dock_clearance = 0.165;
  double robot_height = 0.10;

  template <class V>
  void Visit(V& v) {
    v("resolution", resolution, 0.0, 10.0, "plain image plans: metres per pixel (0 = not given)");
    v("free_above", free_above, 0.0, 254.0, "plain image plans: free where grey value > this (ipa maps: 250)");
    v("vector_resolution", vector_resolution, 0.002, 0.02, "raster cell of vector plans [m] (issue 2: <= 0.02)");
    v("wall_height", wall_height, 0.2, 50.0, "wall height of plans without one [m] (DESIGN.md §4: 2.5)");
    v("houseexpo_wall_thickness", houseexpo_wall_thickness, 0.02, 1.0, "HouseExpo outer wall band [m]");
    v("dock_clearance", dock_clearance, 0.0, 1.0, "dock must be this far from obstacles [m] (§5.1: radius 0.165)");
    v("robot_height", robot_height, 0.01, 1.0, "obstacles below this block the dock [m] (§5.1: 0.1)");
  }
};

// Which reader handles a path (by extension, and for YAML by its keys).
enum class PlanFormat { kRosMapYaml, kVectorPlanYaml, kHouseExpoJson, kPlainImage };
PlanFormat DetectPlanFormat(const std::string& path);

FloorPlan LoadFloorPlan(const std::string& path, const PlanImportOptions& options = {});

}  // namespace meander::world
