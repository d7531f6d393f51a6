#include "meander/world/panoramic_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/io/image_io.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {
namespace {

FloorPlan UniformRoom(double w, double d, double wall_height) {
  FloorPlan room = MakeRectangleRoom(w, d, wall_height, 0.02);
  room.texture.kind = "uniform";
  return room;
}

// Elevation [deg] of the top edge of a uniform wall in one column: the sum of the rows' wall
// coverage fractions (a wall fills a column from the horizon up to its top edge).
double WallTopElevation(const Panorama& p, int col) {
  const double wall = SolidTexture::kUniformGrey, ceiling = RendererOptions{}.ceiling_grey;
  double deg = 0.0;
  for (int r = 0; r < p.height; ++r) deg += (p.at(r, col) - ceiling) / (wall - ceiling);
  return deg;
}

TEST(PanoramicRenderer, WallTopAppearsAtTheGeometricElevation) {
  const double h = 0.6;  // low walls so that their tops lie inside a 30-row view
  const FloorPlan room = UniformRoom(6.0, 6.0, h);
  const PanoramicRenderer renderer(room, RendererOptions{});
  for (double r : {0.9, 1.0, 1.5, 2.0, 3.0}) {
    // Facing the wall x = 6 at distance r, perpendicularly (column 0).
    const Panorama p = renderer.Render(Pose2(6.0 - r, 3.0, 0.0));
    const double expected = RadToDeg(std::atan((h - 0.1) / r));
    EXPECT_NEAR(WallTopElevation(p, 0), expected, 1.0) << "r = " << r;
    // Sub-pixel accuracy is what the averaging buys; a pixel is the stated bound.
    EXPECT_NEAR(WallTopElevation(p, 0), expected, 0.5) << "r = " << r;
  }
}

TEST(PanoramicRenderer, CloserWallsLookLarger) {
  const FloorPlan room = UniformRoom(6.0, 6.0, 0.6);
  const PanoramicRenderer renderer(room, RendererOptions{});
  double previous = 90.0;
  for (double r : {0.5, 0.9, 1.6, 2.8, 4.5}) {
    const double top = WallTopElevation(renderer.Render(Pose2(6.0 - r, 3.0, 0.0)), 0);
    EXPECT_LT(top, previous) << "r = " << r;
    previous = top;
  }
}

TEST(PanoramicRenderer, TurningByKDegreesRollsTheImageByExactlyKColumns) {
  FloorPlan room = MakeRectangleRoom(4.0, 3.0, 2.5, 0.02);
  AddTable(room, "table", {2.2, 0.6}, {3.0, 1.4});
  const PanoramicRenderer renderer(room, RendererOptions{});
  for (double theta0 : {0.3, -2.9, 3.1}) {
    const Panorama base = renderer.Render(Pose2(1.3, 1.7, theta0));
    for (int k : {1, 17, 90, 200, 359}) {
      const Panorama turned = renderer.Render(Pose2(1.3, 1.7, WrapAngle(theta0 + DegToRad(k))));
      int mismatches = 0;
      for (int r = 0; r < base.height; ++r)
        for (int c = 0; c < base.width; ++c)
          if (turned.at(r, c) != base.at(r, (c + k) % base.width)) ++mismatches;
      EXPECT_EQ(mismatches, 0) << "theta0 " << theta0 << " k " << k;
    }
  }
}

TEST(PanoramicRenderer, CeilingRowsAreUniformGrey) {
  // Walls 0.5 m high, at least 1 m away: above atan(0.4 / 1) = 21.8 deg no wall is visible
  // anywhere, so the upper rows are pure ceiling.
  FloorPlan room = MakeRectangleRoom(2.0, 2.0, 0.5, 0.02);
  const PanoramicRenderer renderer(room, RendererOptions{});
  const Panorama p = renderer.Render(Pose2(1.0, 1.0, 0.2));
  const int ceiling_rows = p.height - static_cast<int>(std::ceil(RadToDeg(std::atan(0.4 / 1.0))));
  ASSERT_EQ(ceiling_rows, 8);
  for (int r = 0; r < ceiling_rows; ++r)
    for (int c = 0; c < p.width; ++c) ASSERT_EQ(p.at(r, c), 128.0f) << r << "," << c;
  // And the textured walls below are not grey everywhere.
  double spread = 0.0;
  for (int c = 0; c < p.width; ++c) spread += std::abs(p.at(p.height - 1, c) - 128.0f);
  EXPECT_GT(spread / p.width, 5.0);
}

TEST(PanoramicRenderer, TableTopIsSeenButOnlyItsLegsBlockLowRays) {
  FloorPlan room = MakeRectangleRoom(5.0, 3.0, 2.5, 0.02);
  FloorPlan with_table = room;
  // Camera at (0.5, 1.5) facing +x; the table spans x 2.0..2.8 (1.5..2.3 m away), legs 5 cm at the corners.
  AddTable(with_table, "table", {2.0, 1.1}, {2.8, 1.9}, 0.72, 0.03, 0.05);
  const Pose2 pose(0.5, 1.5, 0.0);
  const Panorama bare = PanoramicRenderer(room, RendererOptions{}).Render(pose);
  const Panorama seen = PanoramicRenderer(with_table, RendererOptions{}).Render(pose);
  const int h = bare.height;
  auto row_of = [&](double elevation_deg) { return h - 1 - static_cast<int>(std::floor(elevation_deg)); };
  // Column 0 passes between the legs: below the far edge of the top's underside
  // (atan(0.59 / 2.3) = 14.4 deg) the far wall is seen exactly as without the table ...
  for (int r = row_of(13.0); r < h; ++r) EXPECT_EQ(seen.at(r, 0), bare.at(r, 0)) << "row " << r;
  // ... while the top's front edge (atan(0.62/1.5) = 22.5 deg down to 14.4 deg) hides the wall.
  double changed = 0.0;
  for (int r = row_of(21.0); r <= row_of(16.0); ++r) changed += std::abs(seen.at(r, 0) - bare.at(r, 0));
  EXPECT_GT(changed, 1.0);
  // Column 346 (-14 deg) meets the near right leg (x 2.0..2.05, y 1.1..1.15): low rays stop there.
  double leg = 0.0;
  for (int r = row_of(5.0); r < h; ++r) leg += std::abs(seen.at(r, 346) - bare.at(r, 346));
  EXPECT_GT(leg / 5.0, 2.0);
}

TEST(PanoramicRenderer, SameInputsSameBytesAndOptionsAreChecked) {
  const FloorPlan room = MakeRectangleRoom(3.0, 3.0, 2.5, 0.02);
  RendererOptions o;
  o.height = 60;
  o.low_pass = true;
  const std::string a = io::EncodePng([&] {
    const Panorama p = RenderPanorama(room, Pose2(1.0, 1.2, 0.4), o);
    io::GrayImage g{p.width, p.height, {}};
    for (float v : p.pixels) g.pixels.push_back(static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 255.0f))));
    return g;
  }());
  const Panorama p1 = RenderPanorama(room, Pose2(1.0, 1.2, 0.4), o);
  const Panorama p2 = RenderPanorama(room, Pose2(1.0, 1.2, 0.4), o);
  EXPECT_EQ(p1.pixels, p2.pixels);
  EXPECT_EQ(p1.width, 360);
  EXPECT_EQ(p1.height, 60);
  EXPECT_FALSE(a.empty());
  RendererOptions bad;
  bad.width = 2;
  EXPECT_THROW(PanoramicRenderer(room, bad), InputError);
  bad = RendererOptions{};
  bad.texture_grid = 100;
  EXPECT_THROW(PanoramicRenderer(room, bad), InputError);
}

}  // namespace
}  // namespace meander::world
