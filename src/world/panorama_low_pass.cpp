#include "meander/world/panorama_low_pass.hpp"

#include <cassert>
#include <cmath>
#include <algorithm>
#include <numbers>
#include <cstddef>
#include <vector>

namespace meander::world {
namespace {

// The periodic kernel of length n whose DFT is H(k) = exp(-(k/n)^2 / (2 s^2)), s in cycles per
// pixel: k[m] = (1/n) sum_k H(k) cos(2 pi k m / n), all n taps. H does not vanish at the Nyquist
// frequency, so the kernel has a small, slowly decaying ringing tail (about 1e-5); it is kept
// whole so that the result is exactly the frequency-domain product.
std::vector<float> KernelFromTransfer(int n, double s) {
  std::vector<double> h(n);
  for (int k = 0; k < n; ++k) {
    const double f = double(k <= n / 2 ? k : k - n) / double(n);
    h[k] = std::exp(-f * f / (2.0 * s * s));
  }
  std::vector<float> taps(n);
  for (int m = 0; m < n; ++m) {
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += h[k] * std::cos(2.0 * std::numbers::pi * double((size_t(k) * m) % n) / double(n));
    taps[m] = static_cast<float>(sum / double(n));
  }
  return taps;
}

// Circular convolution of every line (length n, `lines` of them, element i of line l at
// data[l * line_stride + i * step]) with the periodic kernel. The loop runs over the kernel
// taps outside and the positions inside, over a tripled copy of the line, so that the inner
// loop is contiguous and vectorises.
void CircularConvolve(std::vector<float>& line3, std::vector<float>& acc, const std::vector<float>& kernel) {
  const size_t n = kernel.size();
  std::fill(acc.begin(), acc.end(), 0.0f);
  for (size_t m = 0; m < n; ++m) {
    const float k = kernel[m];
    const float* src = line3.data() + n - m;  // src[c] = line[(c - m) mod n]
    for (size_t c = 0; c < n; ++c) acc[c] += k * src[c];
  }
}

}  // namespace

PanoramaLowPass::PanoramaLowPass(int width, int height, double relative_cutoff)
    : width_(width), height_(height) {
  const double s = relative_cutoff * 0.5;  // the maximal frequency is 0.5 cycles per pixel
  if (width > 0 && height > 0) {
    kernel_x_ = KernelFromTransfer(width, s);
    kernel_y_ = KernelFromTransfer(2 * height, s);
  }
}

void PanoramaLowPass::Apply(Panorama& img) const {
  if (img.empty()) return;
  assert(img.width == width_ && img.height == height_);
  const int w = width_, h = height_;
  // Horizontal, circular.
  std::vector<float> line3(3 * size_t(w)), acc(w);
  for (int r = 0; r < h; ++r) {
    for (int rep = 0; rep < 3; ++rep)
      for (int c = 0; c < w; ++c) line3[size_t(rep) * w + c] = img.at(r, c);
    CircularConvolve(line3, acc, kernel_x_);
    for (int c = 0; c < w; ++c) img.at(r, c) = acc[c];
  }
  // Vertical, mirrored: a period of 2h in which sample r and 2h-1-r are equal.
  const int n = 2 * h;
  std::vector<float> col3(3 * size_t(n)), accv(n);
  for (int c = 0; c < w; ++c) {
    for (int rep = 0; rep < 3; ++rep)
      for (int r = 0; r < n; ++r) col3[size_t(rep) * n + r] = img.at(r < h ? r : n - 1 - r, c);
    CircularConvolve(col3, accv, kernel_y_);
    for (int r = 0; r < h; ++r) img.at(r, c) = accv[r];
  }
}

void GaussianLowPass(Panorama& img, double relative_cutoff) {
  if (img.empty()) return;
  PanoramaLowPass(img.width, img.height, relative_cutoff).Apply(img);
}

}  // namespace meander::world
