#include "meander/io/image_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/io/canvas.hpp"

namespace meander::io {
namespace {

std::filesystem::path TempDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("meander_img_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Each test of this file writes into TempDir(); the folder goes when the test ends.
class ImageIo : public ::testing::Test {
 protected:
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(TempDir(), ec);
  }
};

TEST_F(ImageIo, PanoramaRoundTripKeepsConventions) {
  Panorama p(360, 30);
  for (int r = 0; r < 30; ++r)
    for (int c = 0; c < 360; ++c) p.at(r, c) = float((r * 7 + c) % 256);
  const std::string path = (TempDir() / "pano.png").string();
  WritePanoramaPng(p, path);
  const Panorama q = ReadPanorama(path);
  ASSERT_EQ(q.width, 360);
  ASSERT_EQ(q.height, 30);
  EXPECT_EQ(q.pixels, p.pixels);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp." + std::to_string(::getpid())));
}

TEST_F(ImageIo, SamePixelsSameBytes) {
  GrayImage g{4, 3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}};
  EXPECT_EQ(EncodePng(g), EncodePng(g));
}

TEST_F(ImageIo, NotAnImageIsAnInputError) {
  const auto path = (TempDir() / "not_an_image.png").string();
  std::ofstream(path) << "hello";
  EXPECT_THROW(ReadGrayImage(path), InputError);
  EXPECT_THROW(ReadGrayImage((TempDir() / "missing.png").string()), InputError);
  const auto empty = (TempDir() / "empty.png").string();
  std::ofstream(empty).close();
  EXPECT_THROW(ReadGrayImage(empty), InputError);
}

TEST(Canvas, WorldFrameHasYUp) {
  Canvas c(0.0, 0.0, 2.0, 1.0, 10.0);
  EXPECT_EQ(c.width(), 20);
  EXPECT_EQ(c.height(), 10);
  c.FillRect({0.0, 0.0}, {0.5, 0.5}, {255, 0, 0});
  // The lower-left world corner is the bottom-left of the picture.
  EXPECT_EQ(c.GetPixel(1, 8).r, 255);
  EXPECT_EQ(c.GetPixel(1, 8).g, 0);
  EXPECT_EQ(c.GetPixel(1, 1).g, 255);
}

}  // namespace
}  // namespace meander::io
