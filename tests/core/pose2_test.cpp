#include "meander/core/pose2.hpp"

#include <gtest/gtest.h>

namespace meander {
namespace {

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 p(1.0, -2.0, 2.5);
  const Pose2 id = p * p.inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
}

TEST(Pose2, TransformMovesPointsIntoTheWorld) {
  const Pose2 p(1.0, 1.0, kPi / 2);
  const Eigen::Vector2d w = p.Transform({1.0, 0.0});
  EXPECT_NEAR(w.x(), 1.0, 1e-12);
  EXPECT_NEAR(w.y(), 2.0, 1e-12);
  const Pose2 q = p * Pose2(1.0, 0.0, kPi / 2);
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 2.0, 1e-12);
  EXPECT_NEAR(q.theta, -kPi, 1e-12);  // pi wraps to -pi
}

}  // namespace
}  // namespace meander
