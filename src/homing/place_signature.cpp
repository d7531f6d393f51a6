#include "meander/homing/place_signature.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meander::homing {

std::vector<float> PlaceSignature(const Panorama& image, const PlaceSignatureOptions& options) {
  std::vector<float> out;
  if (image.empty() || options.bands < 1 || options.harmonics < 1) return out;
  const int W = image.width, H = image.height;
  const int bands = std::min(options.bands, H);
  const int harmonics = std::min(options.harmonics, W / 2 + 1);
  std::vector<double> column(W), cos_table(W), sin_table(W);
  for (int j = 0; j < W; ++j) {
    cos_table[j] = std::cos(2.0 * 3.14159265358979323846 * j / W);
    sin_table[j] = std::sin(2.0 * 3.14159265358979323846 * j / W);
  }
  out.reserve(size_t(bands) * harmonics);
  for (int b = 0; b < bands; ++b) {
    // Rows counted from the horizon: band b holds rows [u0, u1) of them (the bottom row is u = 0).
    const int u0 = b * H / bands, u1 = (b + 1) * H / bands;
    std::fill(column.begin(), column.end(), 0.0);
    for (int u = u0; u < u1; ++u) {
      const float* row = &image.pixels[size_t(H - 1 - u) * W];
      for (int c = 0; c < W; ++c) column[c] += row[c];
    }
    for (double& v : column) v /= (u1 - u0);
    for (int k = 0; k < harmonics; ++k) {
      double re = 0.0, im = 0.0;
      for (int c = 0, j = 0; c < W; ++c, j = (j + k) % W) {  // j = k·c mod W
        re += column[c] * cos_table[j];
        im -= column[c] * sin_table[j];
      }
      out.push_back(static_cast<float>(std::hypot(re, im) / W));
    }
  }
  return out;
}

double SignatureDistance(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d += std::abs(double(a[i]) - double(b[i]));
  return d;
}

}  // namespace meander::homing
