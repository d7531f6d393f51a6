#pragma once
// Furniture as authored (DESIGN.md §4) and its expansion into solid pieces for the 2.5-D grid.
//
// A solid item (sofa, bed, wardrobe, kitchen counter, a chair's backrest) is one piece
// [z_min, z_max] over its polygon, usually from the floor (z_min = 0). An item with `legs` is a
// table or chair: its [z_min, z_max] is the top (table ~0.70–0.75 m, seat ~0.45 m) which the camera
// sees but a 0.1 m robot passes under, and four square legs run from the floor up to z_min at the
// corners of the polygon's bounding box — the only parts that block the robot.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct TableLegs {
  double size = 0.05;   // [m] side of a square leg
  double inset = 0.03;  // [m] distance of a leg from the top's edge
};

struct FurnitureItem {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  // [m] world frame, closed implicitly
  double z_min = 0.0, z_max = 0.0;       // [m] solid extent; with legs: the top's extent
  std::optional<TableLegs> legs;
};

// The item as solid pieces: itself, or "<name>/top" plus "<name>/leg1".."<name>/leg4".
std::vector<FurniturePiece> ExpandFurniture(const FurnitureItem& item);

// Polygon area (absolute, shoelace) and centroid of the vertices, for drawing and checks.
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace meander::world
