// The place signature (homing/place_signature.hpp): blind to the robot's heading, near for near
// places, far for another room.

#include "meander/homing/place_signature.hpp"

#include <gtest/gtest.h>

#include "testing/circular_room.hpp"

namespace meander::homing {
namespace {

using testing::CircularRoom;

TEST(PlaceSignature, ATurnOnTheSpotLeavesItUnchanged) {
  const CircularRoom room(2.0, 7);
  const Panorama a = room.Render(Pose2(0.3, -0.2, 0.0), 360, 30);
  // The same place, turned by 37 columns: the image shifted cyclically along the azimuth.
  const Panorama b = room.Render(Pose2(0.3, -0.2, DegToRad(37.0)), 360, 30);
  const std::vector<float> sa = PlaceSignature(a), sb = PlaceSignature(b);
  ASSERT_EQ(sa.size(), 3u * 16u);
  double norm = 0.0;
  for (float v : sa) norm += std::abs(v);
  EXPECT_LT(SignatureDistance(sa, sb), 1e-3 * norm);
}

TEST(PlaceSignature, NearPlacesAreNearerThanTheSameSpotInAnotherRoom) {
  const CircularRoom a(2.0, 7), b(2.0, 99);
  const Pose2 here(0.1, 0.1, 0.6);
  const std::vector<float> s = PlaceSignature(a.Render(here, 360, 30));
  const double near = SignatureDistance(s, PlaceSignature(a.Render(Pose2(0.25, 0.0, -1.0), 360, 30)));
  const double far = SignatureDistance(s, PlaceSignature(a.Render(Pose2(-1.2, 0.9, 2.0), 360, 30)));
  const double other_room = SignatureDistance(s, PlaceSignature(b.Render(here, 360, 30)));
  EXPECT_LT(near, far);
  EXPECT_LT(near, other_room);
  EXPECT_TRUE(PlaceSignature(Panorama{}).empty());
  EXPECT_TRUE(std::isinf(SignatureDistance(s, {})));
}

}  // namespace
}  // namespace meander::homing
