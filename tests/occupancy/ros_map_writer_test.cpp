#include "meander/occupancy/ros_map_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "meander/core/error.hpp"
#include "meander/io/atomic_file.hpp"

namespace meander::occupancy {
namespace {

TEST(RosMapWriter, WritesTrinaryPgmTopRowFirstAndYaml) {
  OccupancyGrid2D g;
  g.geometry.width = 3;
  g.geometry.height = 2;
  g.geometry.resolution = 0.05;
  g.geometry.origin_x = -1.0;
  g.geometry.origin_y = 2.0;
  g.cells = {CellState::kFree, CellState::kOccupied, CellState::kUnknown,  // row 0 (lowest y)
             CellState::kOccupied, CellState::kFree, CellState::kFree};   // row 1
  const auto dir = std::filesystem::path(MEANDER_BINARY_DIR) / "test_out" / "ros_map_writer";
  std::filesystem::remove_all(dir);
  const std::string yaml = (dir / "m.yaml").string();
  WriteRosOccupancyMap(g, yaml);
  const std::string pgm = io::ReadFile((dir / "m.pgm").string());
  const std::string header = "P5\n3 2\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 6);
  EXPECT_EQ(pgm.substr(0, header.size()), header);
  const std::string px = pgm.substr(header.size());
  EXPECT_EQ(uint8_t(px[0]), 0);    // image row 0 = grid row 1
  EXPECT_EQ(uint8_t(px[1]), 254);
  EXPECT_EQ(uint8_t(px[3]), 254);
  EXPECT_EQ(uint8_t(px[4]), 0);
  EXPECT_EQ(uint8_t(px[5]), 205);
  const std::string y = io::ReadFile(yaml);
  EXPECT_NE(y.find("image: m.pgm"), std::string::npos);
  EXPECT_NE(y.find("origin: [-1, 2, 0.0]"), std::string::npos);
  EXPECT_NE(y.find("resolution: 0.05"), std::string::npos);
  EXPECT_THROW(WriteRosOccupancyMap(g, (dir / "m.png").string()), InputError);
}

}  // namespace
}  // namespace meander::occupancy
