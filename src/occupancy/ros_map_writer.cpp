#include "meander/occupancy/ros_map_writer.hpp"

#include <cassert>
#include <cstdio>
#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"

namespace meander::occupancy {
namespace {

std::string Number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string PgmPathFor(const std::string& yaml_path) {
  std::filesystem::path p(yaml_path);
  if (p.extension() != ".yaml")
    throw InputError(yaml_path, "", "a ROS map's description must end in .yaml");
  return p.replace_extension(".pgm").string();
}

std::vector<uint8_t> FlipRows(const GridGeometry& g, const std::vector<uint8_t>& bottom_up) {
  std::vector<uint8_t> img(g.size());
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) img[size_t(g.height - 1 - r) * g.width + c] = bottom_up[g.Index(c, r)];
  return img;
}

void WriteBoth(const GridGeometry& g, const std::vector<uint8_t>& bottom_up, const std::string& yaml_path,
               const std::string& mode) {
  const std::string pgm = PgmPathFor(yaml_path);
  io::WriteFileAtomic(pgm, EncodePgm(g.width, g.height, FlipRows(g, bottom_up)));
  std::string y;
  y += "image: " + std::filesystem::path(pgm).filename().string() + "\n";
  y += "mode: " + mode + "\n";
  y += "resolution: " + Number(g.resolution) + "\n";
  y += "origin: [" + Number(g.origin_x) + ", " + Number(g.origin_y) + ", 0.0]\n";
  y += "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  io::WriteFileAtomic(yaml_path, y);
}

}  // namespace

std::string EncodePgm(int width, int height, const std::vector<uint8_t>& pixels) {
  assert(pixels.size() == size_t(width) * size_t(height));
  std::string s = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  s.append(reinterpret_cast<const char*>(pixels.data()), pixels.size());
  return s;
}

void WriteRosOccupancyMap(const OccupancyGrid2D& grid, const std::string& yaml_path) {
  std::vector<uint8_t> v(grid.cells.size());
  for (size_t i = 0; i < v.size(); ++i) {
    switch (grid.cells[i]) {
      case CellState::kFree: v[i] = 254; break;
      case CellState::kOccupied: v[i] = 0; break;
      case CellState::kUnknown: v[i] = 205; break;
    }
  }
  WriteBoth(grid.geometry, v, yaml_path, "trinary");
}

void WriteRosRawMap(const GridGeometry& geometry, const std::vector<uint8_t>& values, const std::string& yaml_path) {
  assert(values.size() == geometry.size());
  WriteBoth(geometry, values, yaml_path, "raw");
}

}  // namespace meander::occupancy
