// nav2 map_server semantics on small synthetic maps written into a scratch folder.

#include <gtest/gtest.h>

#include "floor_plan_test_util.hpp"
#include "meander/world/floor_plan_loader.hpp"
#include "meander/world/ros_map_yaml.hpp"

namespace meander::world {
namespace {

using testing::Pgm5;
using testing::Png;
using testing::RosYaml;
using testing::ScratchDir;
using testing::WriteText;

constexpr CellClass F = CellClass::kFree, O = CellClass::kOccupied, U = CellClass::kUnknown;

// The classes of a one-row map in image order (grid row 0 = the only row).
std::vector<CellClass> Row(const FloorPlan& p) {
  std::vector<CellClass> v;
  for (int c = 0; c < p.grid.width; ++c) v.push_back(p.cells[p.grid.Index(c, 0)]);
  return v;
}

// Grey values around the thresholds: occ = 1 - v/255. With occupied 0.65 / free 0.196:
//   0 → occ 1 (occupied); 80 → 0.686 (occupied); 90 → 0.647 (unknown); 100 → 0.608 (unknown);
//   205 → 0.19608 (unknown: not < 0.196); 206 → 0.192 (free); 254 → free.
const std::vector<uint8_t> kGreys = {0, 80, 90, 100, 205, 206, 254};

TEST(RosMapNav2, TrinaryThresholdsAreStrictAsInNav2) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", Pgm5(7, 1, kGreys));
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.pgm")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, O, U, U, U, F, F}));
}

TEST(RosMapNav2, FreeThresholdOfTheFileDecidesWhether205IsFree) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", Pgm5(7, 1, kGreys));
  const FloorPlan p =
      LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.pgm", "", "occupied_thresh: 0.65\nfree_thresh: 0.25\n")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, O, U, U, F, F, F}));
}

TEST(RosMapNav2, NegateSwapsBlackAndWhite) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", Pgm5(7, 1, kGreys));
  std::string y = RosYaml("m.pgm");
  y.replace(y.find("negate: 0"), 9, "negate: 1");
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", y));
  // occ = v/255: 0 → free, 80 → 0.31 unknown, 205 → 0.80 occupied, 254 → occupied.
  EXPECT_EQ(Row(p), (std::vector<CellClass>{F, U, U, U, O, O, O}));
}

TEST(RosMapNav2, ScaleModeInBetweenIsUnknownAndAlphaMakesUnknown) {
  const auto dir = ScratchDir();
  // RGBA: opaque black, opaque white, opaque mid grey, half-transparent white, transparent black.
  const std::vector<uint8_t> rgba = {0, 0, 0, 255, 255, 255, 255, 255, 128, 128, 128, 255,
                                     255, 255, 255, 128, 0, 0, 0, 0};
  WriteText(dir / "m.png", Png(5, 1, 6, rgba));
  const FloorPlan scale = LoadFloorPlan(WriteText(dir / "s.yaml", RosYaml("m.png", "mode: scale\n")));
  EXPECT_EQ(Row(scale), (std::vector<CellClass>{O, F, U, U, U}));
  // Trinary averages alpha in as a fourth channel (nav2): half-transparent white has shade
  // (3 + 128/255)/4 = 0.875 → occ 0.125 → free; transparent black has shade 0 → occupied.
  const FloorPlan tri = LoadFloorPlan(WriteText(dir / "t.yaml", RosYaml("m.png")));
  EXPECT_EQ(Row(tri), (std::vector<CellClass>{O, F, U, F, O}));
}

TEST(RosMapNav2, TransparentWhiteIsUnknownInTrinary) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.png", Png(2, 1, 4, {255, 0, 255, 255}));  // grey+alpha: transparent white, opaque white
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.png")));
  // shade (3·1 + 0)/4 = 0.75 → occ 0.25, between 0.196 and 0.65.
  EXPECT_EQ(Row(p), (std::vector<CellClass>{U, F}));
}

TEST(RosMapNav2, RawModeUsesThePixelValueAsOccupancy) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", Pgm5(5, 1, {0, 10, 50, 100, 200}));
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.pgm", "mode: raw\n")));
  // v/100: 0 free, 0.1 free, 0.5 unknown, 1.0 occupied; 200 > 100 unknown.
  EXPECT_EQ(Row(p), (std::vector<CellClass>{F, F, U, O, U}));
}

TEST(RosMapNav2, RgbIsTheMeanOfTheChannels) {
  const auto dir = ScratchDir();
  // red: mean 85 → occ 0.667 occupied; cyan: mean 170 → occ 0.333 unknown; white free.
  WriteText(dir / "m.png", Png(3, 1, 2, {255, 0, 0, 0, 255, 255, 255, 255, 255}));
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.png")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, U, F}));
}

TEST(RosMapNav2, GreyPngMatchesPgm) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.png", Png(7, 1, 0, kGreys));
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.png")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, O, U, U, U, F, F}));
}

TEST(RosMapNav2, AsciiPgmWithCommentsEqualsBinary) {
  const auto dir = ScratchDir();
  WriteText(dir / "a.pgm",
            "P2\n# created by hand\n# another comment\n7 # width\n1\n# maxval next\n255\n"
            "0 80 90 # a comment inside the raster\n100 205\n206 254\n");
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "a.yaml", RosYaml("a.pgm")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, O, U, U, U, F, F}));
}

TEST(RosMapNav2, SixteenBitPgmScalesByMaxval) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", "P2\n3 1\n1000\n0 500 1000\n");
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.pgm")));
  EXPECT_EQ(Row(p), (std::vector<CellClass>{O, U, F}));
  std::string p5 = "P5\n2 1\n65535\n";
  p5 += std::string("\x00\x00\xff\xff", 4);
  WriteText(dir / "b.pgm", p5);
  const FloorPlan q = LoadFloorPlan(WriteText(dir / "b.yaml", RosYaml("b.pgm")));
  EXPECT_EQ(Row(q), (std::vector<CellClass>{O, F}));
}

TEST(RosMapNav2, ImageRowZeroIsTheHighestYAndOriginPlacesTheGrid) {
  const auto dir = ScratchDir();
  // 3 x 2 image: top row black at the left, bottom row white.
  WriteText(dir / "m.pgm", Pgm5(3, 2, {0, 254, 254, 254, 254, 254}));
  std::string y = RosYaml("m.pgm");
  y.replace(y.find("origin: [0.0, 0.0, 0.0]"), 23, "origin: [-1.0, 2.0, 0.0]");
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", y));
  ASSERT_EQ(p.grid.width, 3);
  ASSERT_EQ(p.grid.height, 2);
  EXPECT_EQ(p.cells[p.grid.Index(0, 1)], O);  // top-left pixel = highest row
  EXPECT_EQ(p.cells[p.grid.Index(0, 0)], F);
  int col = 0, row = 0;
  ASSERT_TRUE(p.grid.CellOf(-0.95, 2.15, &col, &row));
  EXPECT_EQ(col, 0);
  EXPECT_EQ(row, 1);
  // Occupied cells are walls of the default height.
  const auto spans = p.Spans(p.grid.Index(0, 1));
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_FLOAT_EQ(spans[0].z_max, 2.5f);
}

TEST(RosMapNav2, ImagePathIsRelativeToTheYamlNotTheWorkingDirectory) {
  const auto dir = ScratchDir();
  std::filesystem::create_directories(dir / "maps" / "img");
  WriteText(dir / "maps" / "img" / "m.pgm", Pgm5(2, 1, {0, 254}));
  const std::string yaml = WriteText(dir / "maps" / "m.yaml", RosYaml("img/m.pgm"));
  EXPECT_EQ(Row(LoadFloorPlan(yaml)), (std::vector<CellClass>{O, F}));
  const std::string abs = WriteText(dir / "abs.yaml", RosYaml((dir / "maps" / "img" / "m.pgm").string()));
  EXPECT_EQ(Row(LoadFloorPlan(abs)), (std::vector<CellClass>{O, F}));
}

TEST(RosMapNav2, ExtensionKeysApply) {
  const auto dir = ScratchDir();
  std::vector<uint8_t> px(20 * 20, 254);
  for (int i = 0; i < 20; ++i) px[i] = px[19 * 20 + i] = px[i * 20] = px[i * 20 + 19] = 0;
  WriteText(dir / "m.pgm", Pgm5(20, 20, px));
  const FloorPlan p = LoadFloorPlan(WriteText(
      dir / "m.yaml", RosYaml("m.pgm",
                              "wall_height: 3.0\ntexture: {seed: 42, kind: uniform, scale: 0.5, contrast: 0.3}\n"
                              "furniture:\n  - {name: box, rect: [0.5, 0.5, 0.8, 0.8], z: [0.0, 0.4]}\n"
                              "  - {name: table, rect: [1.0, 1.0, 1.6, 1.5], z: [0.7, 0.74], legs: {size: 0.1, inset: 0.0}}\n"
                              "dock: [0.4, 1.5, 0.5]\nname: tiny\n")));
  EXPECT_EQ(p.name, "tiny");
  EXPECT_DOUBLE_EQ(p.wall_height, 3.0);
  EXPECT_EQ(p.texture.seed, 42u);
  EXPECT_EQ(p.texture.kind, "uniform");
  EXPECT_EQ(p.furniture.size(), 1u + 5u);
  ASSERT_TRUE(p.dock.has_value());
  EXPECT_DOUBLE_EQ(p.dock->theta, 0.5);
  int col = 0, row = 0;
  ASSERT_TRUE(p.grid.CellOf(0.65, 0.65, &col, &row));
  EXPECT_TRUE(p.BlocksBelow(p.grid.Index(col, row), 0.1));
  ASSERT_TRUE(p.grid.CellOf(1.35, 1.25, &col, &row));  // under the table top
  EXPECT_FALSE(p.BlocksBelow(p.grid.Index(col, row), 0.1));
  EXPECT_TRUE(p.BlocksAtHeight(p.grid.Index(col, row), 0.72));
  ASSERT_TRUE(p.grid.CellOf(1.05, 1.05, &col, &row));  // a leg
  EXPECT_TRUE(p.BlocksBelow(p.grid.Index(col, row), 0.1));
  // Walls take the plan's height.
  EXPECT_FLOAT_EQ(p.Spans(p.grid.Index(0, 0))[0].z_max, 3.0f);
}

TEST(RosMapNav2, PlainMapsTakeTheImportWallHeight) {
  const auto dir = ScratchDir();
  WriteText(dir / "m.pgm", Pgm5(2, 1, {0, 254}));
  PlanImportOptions o;
  o.wall_height = 3.3;
  const FloorPlan p = LoadFloorPlan(WriteText(dir / "m.yaml", RosYaml("m.pgm")), o);
  EXPECT_FLOAT_EQ(p.Spans(p.grid.Index(0, 0))[0].z_max, 3.3f);
  // A wall_height key in the file wins.
  const FloorPlan q = LoadFloorPlan(WriteText(dir / "k.yaml", RosYaml("m.pgm", "wall_height: 2.0\n")), o);
  EXPECT_FLOAT_EQ(q.Spans(q.grid.Index(0, 0))[0].z_max, 2.0f);
}

TEST(RosMapNav2, ClassifierMatchesNav2OnTheBoundaries) {
  // occ exactly at a threshold is neither occupied (needs >) nor free (needs <).
  EXPECT_EQ(ClassifyNav2Pixel(MapMode::kTrinary, false, 0.65, 0.25, 0.35, 0.35, 1.0), U);
  EXPECT_EQ(ClassifyNav2Pixel(MapMode::kTrinary, false, 0.65, 0.25, 0.75, 0.75, 1.0), U);
  EXPECT_EQ(ClassifyNav2Pixel(MapMode::kTrinary, false, 0.65, 0.25, 0.7501, 0.7501, 1.0), F);
  EXPECT_EQ(ClassifyNav2Pixel(MapMode::kScale, false, 0.65, 0.25, 1.0, 1.0, 0.999), U);
}

}  // namespace
}  // namespace meander::world
