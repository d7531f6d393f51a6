#pragma once
// Internal to the world module: a map image as normalised channel values, read with nav2's
// channel semantics in mind (grey, grey+alpha, RGB, RGBA; 8 or 16 bit). PGM (P2 and P5, with
// comments, any maxval) is parsed here because OpenCV does not read P2 with comments reliably;
// everything else goes through OpenCV.

#include <string>
#include <vector>

namespace meander::world::internal {

struct RasterImage {
  int width = 0, height = 0;
  int colour_channels = 1;  // 1 = grey, 3 = RGB
  bool has_alpha = false;
  // Per pixel, row 0 at the top: colour_channels values then alpha (if any), each in [0, 1].
  std::vector<float> data;

  int stride() const { return colour_channels + (has_alpha ? 1 : 0); }
  const float* Pixel(int col, int row) const { return &data[(size_t(row) * width + col) * stride()]; }
};

// Throws InputError(path, "", ...) when missing, empty, truncated or not an image.
RasterImage ReadRasterImage(const std::string& path);
// PGM from bytes (P2 or P5); `path` only for messages.
RasterImage ParsePgm(const std::string& bytes, const std::string& path);
bool LooksLikePgm(const std::string& bytes);

}  // namespace meander::world::internal
