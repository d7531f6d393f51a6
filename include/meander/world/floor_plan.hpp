#pragma once
// The simulated world's truth: an apartment floor plan as a 2.5-D grid (DESIGN.md §4).
// Only the world side (world, sim) and the evaluation read it; the robot side never does.
//
// Grid convention: cell (col, row) covers x in [origin_x + col*res, origin_x + (col+1)*res) and
// y in [origin_y + row*res, ...): row 0 is the LOWEST y (unlike an image file, whose row 0 is
// the top). Cell index = row * width + col.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::world {

struct GridGeometry {
  int width = 0;            // cells along x
  int height = 0;           // cells along y
  double resolution = 0.0;  // [m] cell side
  double origin_x = 0.0;    // [m] world x of the lower-left corner of cell (0, 0)
  double origin_y = 0.0;    // [m]

  size_t size() const { return size_t(width) * size_t(height); }
  bool Contains(int col, int row) const { return col >= 0 && row >= 0 && col < width && row < height; }
  size_t Index(int col, int row) const { return size_t(row) * width + col; }
  Eigen::Vector2d CellCenter(int col, int row) const {
    return {origin_x + (col + 0.5) * resolution, origin_y + (row + 0.5) * resolution};
  }
  // Cell containing (x, y); false when outside the grid.
  bool CellOf(double x, double y, int* col, int* row) const {
    const double fc = std::floor((x - origin_x) / resolution), fr = std::floor((y - origin_y) / resolution);
    *col = static_cast<int>(fc);
    *row = static_cast<int>(fr);
    return fc >= 0 && fr >= 0 && fc < width && fr < height;
  }
  double x_max() const { return origin_x + width * resolution; }
  double y_max() const { return origin_y + height * resolution; }
};

// What the source map says of a cell (nav2 trinary semantics).
enum class CellClass : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// A vertical extent of solid matter in a cell [m above the floor].
struct Span {
  float z_min = 0.0f;
  float z_max = 0.0f;
};

struct FurniturePiece {
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  // [m], world frame, closed implicitly
  double z_min = 0.0, z_max = 0.0;       // [m]
};

// Solid-texture parameters for the walls and furniture (DESIGN.md §3: 1/f amplitude spectrum).
struct TextureSpec {
  uint64_t seed = 1;
  std::string kind = "pink";  // 1/f ("pink") noise; "uniform" = a flat grey (textureless)
  double scale = 1.0;         // [m] size of the coarsest texture features
  double contrast = 1.0;      // relative amplitude
};

struct FloorPlan {
  std::string source;  // file it was loaded from (for messages)
  std::string name;
  GridGeometry grid;
  std::vector<CellClass> cells;  // grid.size() entries
  // Solid spans per cell in CSR form: the spans of cell i are span_data[span_begin[i] .. span_begin[i+1]).
  // Occupied and unknown cells (walls) have one span [0, wall_height]; furniture adds its own.
  std::vector<uint32_t> span_begin;  // grid.size() + 1 entries
  std::vector<Span> span_data;
  double wall_height = 2.5;  // [m]
  TextureSpec texture;
  std::vector<FurniturePiece> furniture;  // as authored (for drawing); already rasterised into spans
  std::optional<Pose2> dock;

  std::span<const Span> Spans(size_t cell) const {
    return {span_data.data() + span_begin[cell], span_data.data() + span_begin[cell + 1]};
  }
  // True when something solid in the cell reaches below height z (e.g. the robot body's top),
  // or the cell is occupied or unknown. Table tops at 0.7 m do not block a 0.1 m robot.
  bool BlocksBelow(size_t cell, double z) const {
    if (cells[cell] != CellClass::kFree) return true;
    for (const Span& s : Spans(cell))
      if (s.z_min < z) return true;
    return false;
  }
  // True when a horizontal ray at height z is stopped in this cell.
  bool BlocksAtHeight(size_t cell, double z) const {
    if (cells[cell] != CellClass::kFree) return true;
    for (const Span& s : Spans(cell))
      if (s.z_min <= z && z <= s.z_max) return true;
    return false;
  }
};

}  // namespace meander::world
