#pragma once
// Building FloorPlans in code: the common last step of every loader (spans from cells and
// furniture) and small synthetic worlds for tests (a rectangular room, boxes, table legs).
//
// The spans of a plan are derived data: RebuildSpans() recomputes them from `cells`,
// `wall_height` and `furniture`, so whoever edits a plan calls it once at the end.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "meander/world/floor_plan.hpp"

namespace meander::world {

// A plan of the given geometry with every cell `fill` and no furniture (spans built).
FloorPlan MakeEmptyPlan(const GridGeometry& grid, CellClass fill, double wall_height = 2.5);

// A closed rectangular room: the free floor is exactly [0, width] x [0, depth] (metres),
// surrounded by walls `wall_thickness` thick (so origin = (-t, -t)), walls `wall_height` high.
// width/depth are rounded to whole cells; pass a resolution that divides them for exact walls.
// The texture seed is 1, no dock, no furniture. For tests and examples.
FloorPlan MakeRectangleRoom(double width, double depth, double wall_height, double resolution,
                            double wall_thickness = 0.1);

// Sets every cell whose centre lies inside the polygon (even-odd rule) to `value`.
// Call RebuildSpans() afterwards.
void SetCellsInPolygon(FloorPlan& plan, const std::vector<Eigen::Vector2d>& polygon, CellClass value);
void SetCellsInRect(FloorPlan& plan, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, CellClass value);

// Axis-aligned rectangle [lo, hi] as a counter-clockwise polygon.
std::vector<Eigen::Vector2d> RectanglePolygon(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

// Appends a solid piece [z_min, z_max] over the polygon and rebuilds the spans.
void AddFurniturePiece(FloorPlan& plan, FurniturePiece piece);
// A box from the floor (sofa, bed, wardrobe, counter): [lo, hi] x [0, z_max].
void AddBox(FloorPlan& plan, const std::string& name, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
            double z_max);
// A table: four square legs (side leg_size, at the corners, inset by leg_inset) from the floor to
// the top, and a top slab [top_z - top_thickness, top_z] over the whole rectangle (DESIGN.md §4:
// the robot passes under the top, the camera sees it). Pieces are named "<name>/leg1".., "<name>/top".
void AddTable(FloorPlan& plan, const std::string& name, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
              double top_z = 0.72, double top_thickness = 0.03, double leg_size = 0.05, double leg_inset = 0.0);

// Recomputes span_begin/span_data: occupied and unknown cells get one span [0, wall_height];
// a free cell gets one span per furniture piece whose polygon contains the cell centre, sorted by
// z_min, overlapping spans merged. Pieces narrower than a cell still mark the cell nearest their
// centroid, so thin legs never vanish at coarse resolutions.
void RebuildSpans(FloorPlan& plan);

// Number of free cells (the floor) — loaders reject plans with none.
size_t CountFreeCells(const FloorPlan& plan);

// Even-odd point-in-polygon test (points exactly on an edge may fall either way).
bool PointInPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace meander::world
