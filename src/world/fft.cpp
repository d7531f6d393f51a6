#include "fft.hpp"

#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

namespace meander::world::internal {

bool IsPowerOfTwo(int n) { return n > 0 && (n & (n - 1)) == 0; }

namespace {

// Twiddles exp(-+2 pi i k / n), k < n/2, each from cos/sin of its exact angle (not by repeated
// multiplication), so the rounding error does not depend on the transform length.
std::vector<std::complex<double>> Twiddles(size_t n, bool inverse) {
  std::vector<std::complex<double>> w(n / 2);
  const double sign = inverse ? 1.0 : -1.0;
  for (size_t k = 0; k < n / 2; ++k) {
    const double ang = sign * 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    w[k] = {std::cos(ang), std::sin(ang)};
  }
  return w;
}

void FftWith(std::span<std::complex<double>> a, const std::vector<std::complex<double>>& twiddles) {
  const size_t n = a.size();
  assert(IsPowerOfTwo(static_cast<int>(n)) && twiddles.size() == n / 2);
  // Bit-reversal permutation, then iterative Cooley-Tukey butterflies.
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const size_t half = len / 2, stride = n / len;
    for (size_t k = 0; k < half; ++k) {
      const std::complex<double> w = twiddles[k * stride];
      for (size_t i = k; i < n; i += len) {
        const std::complex<double> u = a[i], v = a[i + half] * w;
        a[i] = u + v;
        a[i + half] = u - v;
      }
    }
  }
}

}  // namespace

void Fft(std::span<std::complex<double>> a, bool inverse) { FftWith(a, Twiddles(a.size(), inverse)); }

void Fft2d(std::vector<std::complex<double>>& data, int rows, int cols, bool inverse) {
  assert(data.size() == size_t(rows) * cols);
  for (int r = 0; r < rows; ++r) Fft(std::span(data.data() + size_t(r) * cols, size_t(cols)), inverse);
  std::vector<std::complex<double>> column(rows);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) column[r] = data[size_t(r) * cols + c];
    Fft(column, inverse);
    for (int r = 0; r < rows; ++r) data[size_t(r) * cols + c] = column[r];
  }
}

void Fft3d(std::vector<std::complex<double>>& cube, int n, bool inverse) {
  const size_t nn = size_t(n), plane = nn * nn;
  assert(cube.size() == plane * nn);
  std::vector<std::complex<double>> line(nn);
  const auto tw = Twiddles(nn, inverse);
  // Along k (contiguous).
  for (size_t ij = 0; ij < plane; ++ij) FftWith(std::span(cube.data() + ij * nn, nn), tw);
  // Along j.
  for (size_t i = 0; i < nn; ++i)
    for (size_t k = 0; k < nn; ++k) {
      for (size_t j = 0; j < nn; ++j) line[j] = cube[(i * nn + j) * nn + k];
      FftWith(line, tw);
      for (size_t j = 0; j < nn; ++j) cube[(i * nn + j) * nn + k] = line[j];
    }
  // Along i.
  for (size_t j = 0; j < nn; ++j)
    for (size_t k = 0; k < nn; ++k) {
      for (size_t i = 0; i < nn; ++i) line[i] = cube[(i * nn + j) * nn + k];
      FftWith(line, tw);
      for (size_t i = 0; i < nn; ++i) cube[(i * nn + j) * nn + k] = line[i];
    }
}

}  // namespace meander::world::internal
