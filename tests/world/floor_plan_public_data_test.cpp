// The public plans in ../shared/data load (skipped when the folder is absent).
// Expected cell counts were computed independently of this code (a 20-line Python count of the
// PGM bytes with nav2's rule and each file's own thresholds).

#include <gtest/gtest.h>

#include <filesystem>

#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {
namespace {

const std::string kData = MEANDER_SOURCE_DIR "/../shared/data";

size_t Count(const FloorPlan& p, CellClass c) { return size_t(std::count(p.cells.begin(), p.cells.end(), c)); }

TEST(PublicData, RosMapsLoadWithTheirOwnThresholds) {
  if (!std::filesystem::is_directory(kData + "/maps")) GTEST_SKIP() << kData << " not present";
  struct Expect {
    const char* name;
    int w, h;
    size_t free, occupied, unknown;
  };
  for (const Expect& e : {Expect{"aws_small_house", 500, 500, 63021, 3442, 183537},
                          Expect{"tidybot_home", 183, 105, 18023, 1192, 0},  // free_thresh 0.25: 205 is free
                          Expect{"hrl_house", 200, 200, 18411, 1136, 20453}}) {
    SCOPED_TRACE(e.name);
    const FloorPlan p = LoadFloorPlan(kData + "/maps/" + e.name + ".yaml");
    EXPECT_EQ(p.grid.width, e.w);
    EXPECT_EQ(p.grid.height, e.h);
    EXPECT_EQ(Count(p, CellClass::kFree), e.free);
    EXPECT_EQ(Count(p, CellClass::kOccupied), e.occupied);
    EXPECT_EQ(Count(p, CellClass::kUnknown), e.unknown);
  }
}

TEST(PublicData, HouseExpoPlansRasteriseAtTwoCentimetres) {
  if (!std::filesystem::is_directory(kData + "/houseexpo")) GTEST_SKIP() << kData << " not present";
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData + "/houseexpo")) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const FloorPlan p = LoadFloorPlan(e.path().string());
    EXPECT_DOUBLE_EQ(p.grid.resolution, 0.02);
    const double area = double(CountFreeCells(p)) * 0.02 * 0.02;
    EXPECT_GT(area, 15.0);
    EXPECT_LT(area, 130.0);
    EXPECT_GT(Count(p, CellClass::kOccupied), 0u);
    ++n;
  }
  EXPECT_EQ(n, 3u);
  // The 2-room home of 6.3 m x 4.7 m: grid = bbox (0.1..6.4, 0.1..4.8) plus wall band and margin.
  const FloorPlan p = LoadFloorPlan(kData + "/houseexpo/1f99717550c31ae321ca2313edceedcc.json");
  EXPECT_NEAR(p.grid.width * 0.02, 6.3 + 2 * 0.14, 0.05);
  EXPECT_NEAR(p.grid.height * 0.02, 4.7 + 2 * 0.14, 0.05);
  // A point inside the kitchen is free, a point on the thin interior wall slit (x ≈ 2.94) is not.
  int col = 0, row = 0;
  ASSERT_TRUE(p.grid.CellOf(1.5, 1.5, &col, &row));
  EXPECT_EQ(p.cells[p.grid.Index(col, row)], CellClass::kFree);
  ASSERT_TRUE(p.grid.CellOf(2.94, 0.5, &col, &row));
  EXPECT_NE(p.cells[p.grid.Index(col, row)], CellClass::kFree);
}

TEST(PublicData, IpaImagesImportWithResolutionAndFreeAbove) {
  if (!std::filesystem::is_directory(kData + "/ipa")) GTEST_SKIP() << kData << " not present";
  PlanImportOptions o;
  o.resolution = 0.05;
  o.free_above = 250;
  size_t lab_free = 0, lab_furnished_free = 0;
  for (const char* f : {"lab_ipa.png", "lab_ipa_furnitures.png", "office_b.png", "office_b_furnitures.png"}) {
    SCOPED_TRACE(f);
    const FloorPlan p = LoadFloorPlan(kData + "/ipa/" + f, o);
    EXPECT_GT(CountFreeCells(p), 1000u);
    EXPECT_GT(Count(p, CellClass::kOccupied), 1000u);
    EXPECT_EQ(Count(p, CellClass::kUnknown), 0u);
    if (std::string(f) == "lab_ipa.png") lab_free = CountFreeCells(p);
    if (std::string(f) == "lab_ipa_furnitures.png") lab_furnished_free = CountFreeCells(p);
  }
  // The furnished variant has less floor than the empty one.
  EXPECT_LT(lab_furnished_free, lab_free);
}

}  // namespace
}  // namespace meander::world
