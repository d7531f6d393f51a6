#pragma once
// Writes 2-D maps in the ROS map_server convention (PGM P5 + YAML), so that nav2, map_server
// and our own floor-plan loader read them back. Both files are written atomically.
//
// The image's row 0 is the grid's HIGHEST row (image files run top-down, the grid bottom-up).

#include <cstdint>
#include <string>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

// Binary PGM (P5, maxval 255) of width x height pixels, row 0 first.
std::string EncodePgm(int width, int height, const std::vector<uint8_t>& pixels);

// Trinary map: free 254, occupied 0, unknown 205 with negate 0, occupied_thresh 0.65 and
// free_thresh 0.196 (map_server's defaults). yaml_path ends in .yaml; the image is written beside
// it with the same stem and .pgm, referenced relatively.
void WriteRosOccupancyMap(const OccupancyGrid2D& grid, const std::string& yaml_path);

// A grid of raw byte values (e.g. coverage counts, clamped by the caller), `mode: raw`.
void WriteRosRawMap(const GridGeometry& geometry, const std::vector<uint8_t>& values,
                    const std::string& yaml_path);

}  // namespace meander::occupancy
