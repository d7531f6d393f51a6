#pragma once
// The paper's optional post-filter for rendered views (§5.5, Fig. 9 bottom): "a Gaussian
// low-pass filter is applied in the frequency domain (relative cutoff frequency 0.3, i.e. the
// standard deviation of the kernel is 0.3 times the maximal frequency)". The maximal frequency
// is the Nyquist frequency, 0.5 cycles per pixel, so the transfer function is
// H(f) = exp(-f^2 / (2 (0.3 * 0.5)^2)) per axis (about a 1.06 px spatial sigma).
//
// Horizontally the panorama is cyclic, so the filter is exactly the DFT multiplication,
// realised as a circular convolution with the whole inverse DFT of H (float arithmetic). Vertically the image is not cyclic; it is mirrored at the top and
// bottom rows (a period of 2H) so that the horizon row does not mix with the top row.

#include <cstddef>  // before panorama.hpp, which uses size_t without including it
#include <vector>

#include "meander/core/panorama.hpp"

namespace meander::world {

// The filter for one image size, with its kernels precomputed (computing them costs about as
// much as filtering, so a renderer keeps one). relative_cutoff > 0; at about 3 and above the
// image is practically unchanged.
class PanoramaLowPass {
 public:
  PanoramaLowPass(int width, int height, double relative_cutoff);
  // image must have the width and height given to the constructor.
  void Apply(Panorama& image) const;

 private:
  int width_, height_;
  std::vector<float> kernel_x_, kernel_y_;  // whole periodic kernels, lengths width and 2*height
};

// One-off convenience: PanoramaLowPass(image.width, image.height, relative_cutoff).Apply(image).
void GaussianLowPass(Panorama& image, double relative_cutoff);

}  // namespace meander::world
