#pragma once
// Internal to the world module (not installed): a small radix-2 complex FFT, written here so
// that the solid texture and its spectrum are the same bytes on every machine and standard
// library (no FFTW, no OpenCV dft whose rounding may change between versions).

#include <complex>
#include <span>
#include <vector>

namespace meander::world::internal {

// In-place FFT of a power-of-two length sequence. inverse = true computes the unnormalised
// inverse transform (the caller divides by n).
void Fft(std::span<std::complex<double>> data, bool inverse);

// In-place 3-D FFT of an n x n x n cube stored with the last index fastest (index = (i*n + j)*n + k),
// n a power of two; unnormalised inverse as above.
void Fft3d(std::vector<std::complex<double>>& cube, int n, bool inverse);

// In-place 2-D FFT of a rows x cols array (row-major), both powers of two.
void Fft2d(std::vector<std::complex<double>>& data, int rows, int cols, bool inverse);

bool IsPowerOfTwo(int n);

}  // namespace meander::world::internal
