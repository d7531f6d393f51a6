#include "meander/world/panorama_low_pass.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace meander::world {
namespace {

// Periodic kernel of length n whose DFT is H(k) = exp(-(k/n)^2 / (2 s^2)), s in cycles per pixel,
// returned as taps for offsets 0..r (symmetric), r chosen where the kernel becomes negligible.
std::vector<double> KernelFromTransfer(int n, double s) {
  std::vector<double> h(n);
  for (int k = 0; k < n; ++k) {
    const double f = double(k <= n / 2 ? k : k - n) / double(n);
    h[k] = std::exp(-f * f / (2.0 * s * s));
  }
  std::vector<double> taps;
  for (int m = 0; m <= n / 2; ++m) {
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += h[k] * std::cos(2.0 * std::numbers::pi * double(k) * m / double(n));
    taps.push_back(sum / double(n));
    if (m > 0 && std::abs(taps.back()) < 1e-9 * taps[0]) break;
  }
  return taps;
}

}  // namespace

void GaussianLowPass(Panorama& img, double relative_cutoff) {
  if (img.empty()) return;
  const int w = img.width, h = img.height;
  const double s = relative_cutoff * 0.5;  // the maximal frequency is 0.5 cycles per pixel
  // Horizontal, circular.
  const std::vector<double> kx = KernelFromTransfer(w, s);
  const int rx = int(kx.size()) - 1;
  std::vector<double> line(w);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) line[c] = img.at(r, c);
    for (int c = 0; c < w; ++c) {
      double acc = kx[0] * line[c];
      for (int m = 1; m <= rx; ++m) {
        // At m = w/2 (w even) both offsets are the same tap of the periodic kernel.
        const double tap = (2 * m == w) ? 0.5 * kx[m] : kx[m];
        acc += tap * (line[((c - m) % w + w) % w] + line[(c + m) % w]);
      }
      img.at(r, c) = static_cast<float>(acc);
    }
  }
  // Vertical, mirrored: period 2h, sample r and 2h-1-r are equal.
  const int n = 2 * h;
  const std::vector<double> ky = KernelFromTransfer(n, s);
  const int ry = int(ky.size()) - 1;
  auto mirror = [&](int i) {
    i = ((i % n) + n) % n;
    return i < h ? i : n - 1 - i;
  };
  std::vector<double> col(h);
  for (int c = 0; c < w; ++c) {
    for (int r = 0; r < h; ++r) col[r] = img.at(r, c);
    for (int r = 0; r < h; ++r) {
      double acc = ky[0] * col[r];
      for (int m = 1; m <= ry; ++m) {
        const double tap = (2 * m == n) ? 0.5 * ky[m] : ky[m];
        acc += tap * (col[mirror(r - m)] + col[mirror(r + m)]);
      }
      img.at(r, c) = static_cast<float>(acc);
    }
  }
}

}  // namespace meander::world
