#include "meander/meander/wall_bend_detector.hpp"

#include <gtest/gtest.h>

namespace meander::meander {
namespace {

// A straight wall: the corrections undo the heading drift of the paper's systematic wheel error
// (η = ∓0.025 on a 0.309 m axle: 0.16 rad/m), a correction every 0.1 m, for 5 m.
TEST(WallBendDetector, AStraightWallsDriftCorrectionsAreNoBend) {
  WallBendDetector d(0.3, 0.5);
  for (int i = 1; i <= 50; ++i) EXPECT_FALSE(d.Add(0.1 * i, -0.016)) << i;
}

// An outer corner rounded on a 0.3 m arc (π/2 in 0.47 m, a correction every 0.05 m turning the
// estimate by 0.167 rad): reported before half of the corner is turned.
TEST(WallBendDetector, ACornerIsABendBeforeHalfOfItIsTurned) {
  WallBendDetector d(0.3, 0.5);
  for (int i = 1; i <= 20; ++i) EXPECT_FALSE(d.Add(0.05 * i, 0.0)) << i;  // 1 m straight first
  double turned = 0.0;
  int k = 0;
  for (bool bent = false; !bent && k < 10; ++k) {
    turned += 0.167;
    bent = d.Add(1.0 + 0.05 * (k + 1), 0.167);
  }
  EXPECT_LT(turned, 3.1416 / 4);
  EXPECT_LE(k, 3);
}

// Turns further back than the window no longer count; limit 0 never reports.
TEST(WallBendDetector, OnlyTurnsWithinTheWindowCountAndZeroIsOff) {
  WallBendDetector d(0.3, 0.5);
  EXPECT_FALSE(d.Add(0.0, 0.25));
  EXPECT_FALSE(d.Add(0.6, 0.25));  // the first is 0.6 m back
  EXPECT_TRUE(d.Add(0.7, 0.1));    // 0.35 within 0.5 m
  d.Reset();
  EXPECT_FALSE(d.Add(0.8, 0.1));
  WallBendDetector off(0.0, 0.5);
  EXPECT_FALSE(off.Add(0.0, 3.0));
}

}  // namespace
}  // namespace meander::meander
