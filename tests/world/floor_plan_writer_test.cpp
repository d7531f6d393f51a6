// Writing a plan as YAML + image and loading it back gives the same world, byte-identically each time.

#include "meander/world/floor_plan_writer.hpp"

#include <gtest/gtest.h>

#include "floor_plan_test_util.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {
namespace {

using testing::ReadBytes;
using testing::ScratchDir;

void ExpectSameWorld(const FloorPlan& a, const FloorPlan& b) {
  EXPECT_EQ(a.grid.width, b.grid.width);
  EXPECT_EQ(a.grid.height, b.grid.height);
  EXPECT_DOUBLE_EQ(a.grid.resolution, b.grid.resolution);
  EXPECT_DOUBLE_EQ(a.grid.origin_x, b.grid.origin_x);
  EXPECT_DOUBLE_EQ(a.grid.origin_y, b.grid.origin_y);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.span_begin, b.span_begin);
  ASSERT_EQ(a.span_data.size(), b.span_data.size());
  for (size_t i = 0; i < a.span_data.size(); ++i) {
    EXPECT_EQ(a.span_data[i].z_min, b.span_data[i].z_min);
    EXPECT_EQ(a.span_data[i].z_max, b.span_data[i].z_max);
  }
  EXPECT_DOUBLE_EQ(a.wall_height, b.wall_height);
  EXPECT_EQ(a.texture.seed, b.texture.seed);
  EXPECT_EQ(a.dock.has_value(), b.dock.has_value());
  if (a.dock && b.dock) {
    EXPECT_DOUBLE_EQ(a.dock->x, b.dock->x);
    EXPECT_DOUBLE_EQ(a.dock->theta, b.dock->theta);
  }
}

TEST(FloorPlanWriter, RoundTripsCellsSpansAndExtensionsInPngAndPgm) {
  FloorPlan plan = MakeRectangleRoom(2.0, 1.5, 3.0, 0.02);
  plan.name = "round trip";
  plan.texture.seed = 77;
  SetCellsInRect(plan, {1.0, 1.0}, {1.2, 1.2}, CellClass::kUnknown);
  AddTable(plan, "table", {0.4, 0.3}, {1.0, 0.8});
  AddBox(plan, "box", {1.5, 0.2}, {1.8, 0.5}, 0.6);
  plan.dock = Pose2(0.3, 1.2, -1.0);
  RebuildSpans(plan);
  const auto dir = ScratchDir();
  for (const char* format : {"png", "pgm"}) {
    SCOPED_TRACE(format);
    const std::string yaml = (dir / (std::string("plan_") + format + ".yaml")).string();
    const std::string image = WriteFloorPlan(plan, yaml, {format});
    EXPECT_TRUE(std::filesystem::exists(image));
    ExpectSameWorld(plan, LoadFloorPlan(yaml));
  }
}

TEST(FloorPlanWriter, SamePlanSameBytes) {
  const FloorPlan plan = LoadFloorPlan(MEANDER_SOURCE_DIR "/floorplans/studio.yaml");
  const auto dir = ScratchDir();
  WriteFloorPlan(plan, (dir / "a.yaml").string());
  WriteFloorPlan(plan, (dir / "b.yaml").string());
  EXPECT_EQ(ReadBytes(dir / "a.png"), ReadBytes(dir / "b.png"));
  std::string a = ReadBytes(dir / "a.yaml"), b = ReadBytes(dir / "b.yaml");
  a.replace(a.find("a.png"), 5, "b.png");
  EXPECT_EQ(a, b);
}

TEST(FloorPlanWriter, UnknownStaysUnknownAndRejectsBadNames) {
  // 205 must reload as unknown, which needs free_thresh below (255 − 205)/255 = 0.19608.
  const std::string y = FloorPlanYaml(MakeRectangleRoom(1.0, 1.0, 2.5, 0.1), "x.png");
  EXPECT_NE(y.find("free_thresh: 0.196\n"), std::string::npos);
  const auto dir = ScratchDir();
  EXPECT_THROW(WriteFloorPlan(MakeRectangleRoom(1.0, 1.0, 2.5, 0.1), (dir / "x.yml").string()), InputError);
  EXPECT_THROW(WriteFloorPlan(MakeRectangleRoom(1.0, 1.0, 2.5, 0.1), (dir / "x.yaml").string(), {"gif"}), InputError);
}

}  // namespace
}  // namespace meander::world
