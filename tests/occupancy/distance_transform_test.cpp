#include "meander/occupancy/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meander/core/random.hpp"

namespace meander::occupancy {
namespace {

TEST(DistanceTransform, MatchesBruteForceOnRandomMasks) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    GridGeometry g;
    g.width = 23;
    g.height = 17;
    g.resolution = 0.05;
    std::vector<uint8_t> mask(g.size(), 0);
    for (auto& m : mask) m = rng.Uniform() < 0.05 ? 1 : 0;
    const auto d = DistanceToMask(g, mask);
    for (int r = 0; r < g.height; ++r) {
      for (int c = 0; c < g.width; ++c) {
        double best = std::numeric_limits<double>::infinity();
        for (int r2 = 0; r2 < g.height; ++r2)
          for (int c2 = 0; c2 < g.width; ++c2)
            if (mask[g.Index(c2, r2)]) best = std::min(best, std::hypot(c - c2, r - r2) * g.resolution);
        if (std::isinf(best)) {
          EXPECT_TRUE(std::isinf(d[g.Index(c, r)]));
        } else {
          EXPECT_NEAR(d[g.Index(c, r)], best, 1e-5) << "seed " << seed << " cell " << c << "," << r;
        }
      }
    }
  }
}

TEST(DistanceTransform, EmptyMaskIsInfinite) {
  GridGeometry g;
  g.width = 4;
  g.height = 3;
  g.resolution = 1.0;
  const auto d = DistanceToMask(g, std::vector<uint8_t>(g.size(), 0));
  for (float v : d) EXPECT_TRUE(std::isinf(v));
}

}  // namespace
}  // namespace meander::occupancy
