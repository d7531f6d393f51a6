// The vectorisable exp of the homing correction's inner loop against std::exp.

#include "meander/localization/internal/fast_exp.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meander::localization::internal {
namespace {

TEST(FastExpNonPositive, RelativeErrorBelow1e15OnItsRange) {
  double worst = 0.0;
  for (double x = -708.0; x <= 0.0; x += 0.000713) {
    const double e = std::exp(x);
    worst = std::max(worst, std::abs(FastExpNonPositive(x) - e) / e);
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(FastExpNonPositive(0.0), 1.0);
  EXPECT_NEAR(FastExpNonPositive(-1.0), std::exp(-1.0), 1e-16);
}

}  // namespace
}  // namespace meander::localization::internal
