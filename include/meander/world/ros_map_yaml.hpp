#pragma once
// ROS map_server maps with nav2's semantics exactly (nav2_map_server map_io.cpp, loadMapYaml and
// loadMapFromFile), plus our extension keys (DESIGN.md §4):
//
// - required keys image, resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh
//   (nav2 requires all six); optional mode (trinary | scale | raw, default trinary);
// - image relative to the YAML's folder unless absolute; image row 0 = the map's highest y;
// - shade = mean of R, G, B in [0, 1] (grey counts as R = G = B); in trinary mode an alpha channel
//   is averaged in as a fourth channel (nav2's "existing behaviour");
//   occ = negate ? shade : 1 − shade;
// - trinary: occupied if occ > occupied_thresh, free if occ < free_thresh, else unknown;
// - scale: unknown if alpha < 1, else as trinary, and nav2's in-between values (0..100, "maybe")
//   are unknown here — not floor, since our world is 2.5-D solid or free;
// - raw: value v = round(255 · shade), values above 100 unknown, else occupied if v/100 >
//   occupied_thresh, free if v/100 < free_thresh, unknown otherwise.
//
// Limits: origin yaw must be 0 (our grid is axis-aligned; nav2 itself ignores yaw in most places).

#include <string>

#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {

enum class MapMode { kTrinary, kScale, kRaw };

// What the source map says of one pixel, given its shade (mean colour, [0, 1]) and alpha ([0, 1]).
// `shade_with_alpha` is nav2's trinary shade when the image has an alpha channel.
CellClass ClassifyNav2Pixel(MapMode mode, bool negate, double occupied_thresh, double free_thresh,
                            double shade, double shade_with_alpha, double alpha);

FloorPlan LoadRosMapYaml(const std::string& yaml_path, const PlanImportOptions& options = {});

}  // namespace meander::world
