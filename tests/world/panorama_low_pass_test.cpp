#include "meander/world/panorama_low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meander::world {
namespace {

TEST(PanoramaLowPass, ConstantStaysConstantAndMeanIsKept) {
  Panorama p(360, 30, 77.0f);
  GaussianLowPass(p, 0.3);
  for (float v : p.pixels) EXPECT_NEAR(v, 77.0f, 1e-3);
}

TEST(PanoramaLowPass, TransferFunctionIsTheGaussianOfThePaper) {
  // A horizontal cosine at frequency f (cycles/px) is scaled by exp(-f^2 / (2 (0.3*0.5)^2)).
  for (int cycles : {10, 45, 90, 180}) {
    Panorama p(360, 8);
    for (int r = 0; r < p.height; ++r)
      for (int c = 0; c < p.width; ++c) p.at(r, c) = 100.0f + 50.0f * float(std::cos(2 * M_PI * cycles * c / 360.0));
    GaussianLowPass(p, 0.3);
    const double f = cycles / 360.0, gain = std::exp(-f * f / (2 * 0.15 * 0.15));
    for (int c = 0; c < 360; c += 37)
      EXPECT_NEAR(p.at(3, c), 100.0 + 50.0 * gain * std::cos(2 * M_PI * cycles * c / 360.0), 1e-3) << cycles;
  }
}

TEST(PanoramaLowPass, HorizonDoesNotBleedIntoTheTopRow) {
  Panorama p(360, 30, 0.0f);
  for (int c = 0; c < 360; ++c) p.at(29, c) = 255.0f;  // bright horizon row
  GaussianLowPass(p, 0.3);
  for (int c = 0; c < 360; ++c) EXPECT_LT(p.at(0, c), 1e-3);
  EXPECT_GT(p.at(29, 0), 100.0f);
  EXPECT_GT(p.at(28, 0), p.at(27, 0));
}

}  // namespace
}  // namespace meander::world
