#pragma once
// Reading and writing images. OpenCV stays behind this header (STYLE.md: wrap libraries at the
// edges); the rest of the project sees Panorama, GrayImage and Canvas.

#include <cstdint>
#include <string>
#include <vector>

#include "meander/core/panorama.hpp"

namespace meander::io {

// An 8-bit single-channel image, row-major, row 0 at the top (as in image files).
struct GrayImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

// Encodes to PNG bytes deterministically (same pixels, same bytes).
std::string EncodePng(const GrayImage& image);
// Writes a panorama as an 8-bit grey PNG (values rounded and clamped to [0, 255]), atomically.
void WritePanoramaPng(const Panorama& pano, const std::string& path);
void WriteGrayPng(const GrayImage& image, const std::string& path);
// Reads any 8-bit image as grey (colour is converted). Throws InputError when the file is missing
// or not an image.
GrayImage ReadGrayImage(const std::string& path);
// A grey image read as a panorama in the project's conventions.
Panorama ReadPanorama(const std::string& path);

}  // namespace meander::io
