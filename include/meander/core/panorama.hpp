#pragma once
// A panoramic grey image in the project's convention (DESIGN.md §3):
//  - `width` columns over 360 degrees, column c centred at azimuth c * 360 / width degrees,
//    counter-clockwise from the robot's heading;
//  - `height` rows of one degree each; row height-1 (the bottom row) covers elevation [0, 1) deg
//    above the horizontal, row 0 the highest;
//  - intensities as float in [0, 255] (an 8-bit PNG rounds them).
// This is sensor data: the robot side (homing) reads it, the world side (renderer) writes it.

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meander {

struct Panorama {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // row-major, pixels[row * width + col]

  Panorama() = default;
  Panorama(int w, int h, float fill = 0.0f) : width(w), height(h), pixels(size_t(w) * h, fill) {}

  bool empty() const { return width == 0 || height == 0; }
  float& at(int row, int col) {
    assert(row >= 0 && row < height && col >= 0 && col < width);
    return pixels[size_t(row) * width + col];
  }
  float at(int row, int col) const {
    assert(row >= 0 && row < height && col >= 0 && col < width);
    return pixels[size_t(row) * width + col];
  }
  // Azimuth of column c's centre [rad], counter-clockwise from the heading.
  double ColumnAzimuth(int c) const { return c * 2.0 * 3.14159265358979323846 / width; }
};

}  // namespace meander
