// Every bad input is an InputError whose message names the file and the field (DESIGN.md §6).

#include <gtest/gtest.h>

#include "floor_plan_test_util.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {
namespace {

using testing::Pgm5;
using testing::RosYaml;
using testing::ScratchDir;
using testing::ThrowsInputError;
using testing::WriteText;

// A 10 x 10 map at 0.1 m: walls on the border, free inside.
std::string Room(const std::filesystem::path& dir) {
  std::vector<uint8_t> px(100, 254);
  for (int i = 0; i < 10; ++i) px[i] = px[90 + i] = px[i * 10] = px[i * 10 + 9] = 0;
  return WriteText(dir / "room.pgm", Pgm5(10, 10, px));
}

class BadRosMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ScratchDir();
    Room(dir_);
  }
  // Writes the YAML and expects loading it to fail naming it and `field`.
  ::testing::AssertionResult Fails(const std::string& yaml, const std::string& field, const std::string& what = "") {
    const std::string path = WriteText(dir_ / "bad.yaml", yaml);
    return ThrowsInputError([&] { LoadFloorPlan(path); }, path, field, what);
  }
  std::filesystem::path dir_;
};

TEST_F(BadRosMap, MissingFile) {
  const std::string path = (dir_ / "nope.yaml").string();
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(path); }, path, "", "not found"));
}

TEST_F(BadRosMap, MalformedYaml) { EXPECT_TRUE(Fails("image: [room.pgm\nresolution: 0.1\n", "", "malformed YAML")); }

TEST_F(BadRosMap, MissingRequiredKeys) {
  EXPECT_TRUE(Fails("image: room.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                    "resolution", "missing"));
  EXPECT_TRUE(Fails("image: room.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
                    "origin", "missing"));
  EXPECT_TRUE(Fails("image: room.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.1\n",
                    "negate", "missing"));
  EXPECT_TRUE(Fails("resolution: 0.1\norigin: [0, 0, 0]\n", "image", "missing"));
}

TEST_F(BadRosMap, UnknownKeyIsATypo) {
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "wall_hieght: 2.0\n"), "wall_hieght", "unknown key"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "texture: {seed: 1, colour: red}\n"), "texture.colour", "unknown key"));
}

TEST_F(BadRosMap, OriginWithTwoValues) {
  std::string y = RosYaml("room.pgm");
  y.replace(y.find("origin: [0.0, 0.0, 0.0]"), 23, "origin: [0.0, 0.0]");
  EXPECT_TRUE(Fails(y, "origin", "3 numbers"));
}

TEST_F(BadRosMap, ResolutionNotPositive) {
  for (const char* r : {"0", "-0.05"}) {
    std::string y = RosYaml("room.pgm");
    y.replace(y.find("resolution: 0.1"), 15, std::string("resolution: ") + r);
    EXPECT_TRUE(Fails(y, "resolution", "allowed (0, 10]")) << r;
  }
}

TEST_F(BadRosMap, WrongTypesAndRanges) {
  std::string y = RosYaml("room.pgm");
  y.replace(y.find("resolution: 0.1"), 15, "resolution: fine");
  EXPECT_TRUE(Fails(y, "resolution", "not a number"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "", "occupied_thresh: 1.5\nfree_thresh: 0.2\n"), "occupied_thresh",
                    "allowed [0, 1]"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "", "occupied_thresh: 0.3\nfree_thresh: 0.5\n"), "free_thresh"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "mode: ternary\n"), "mode", "trinary, scale, raw"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "wall_height: 0\n"), "wall_height", "allowed [0.2, 50]"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "texture: {kind: plaid}\n"), "texture.kind", "pink, uniform"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "dock: [0.5, 0.5]\n"), "dock", "3 numbers"));
}

TEST_F(BadRosMap, ImageMissingOrNotAnImage) {
  EXPECT_TRUE(Fails(RosYaml("missing.pgm"), "image", "missing.pgm"));
  WriteText(dir_ / "text.png", "this is not a picture\n");
  EXPECT_TRUE(Fails(RosYaml("text.png"), "image", "not a readable image"));
}

TEST_F(BadRosMap, EmptyOrTruncatedPgm) {
  WriteText(dir_ / "empty.pgm", "");
  EXPECT_TRUE(Fails(RosYaml("empty.pgm"), "image", "empty"));
  WriteText(dir_ / "short.pgm", "P5\n10 10\n255\n" + std::string(50, '\xfe'));
  EXPECT_TRUE(Fails(RosYaml("short.pgm"), "image", "truncated PGM"));
  WriteText(dir_ / "header.pgm", "P5\n10 ");
  EXPECT_TRUE(Fails(RosYaml("header.pgm"), "image", "truncated PGM"));
  WriteText(dir_ / "ascii.pgm", "P2\n3 2\n255\n0 0 0\n254\n");
  EXPECT_TRUE(Fails(RosYaml("ascii.pgm"), "image", "truncated PGM"));
  WriteText(dir_ / "big.pgm", "P2\n2 1\n255\n0 300\n");
  EXPECT_TRUE(Fails(RosYaml("big.pgm"), "image", "exceeds maxval"));
}

TEST_F(BadRosMap, NoFreeSpace) {
  WriteText(dir_ / "black.pgm", Pgm5(4, 4, std::vector<uint8_t>(16, 0)));
  EXPECT_TRUE(Fails(RosYaml("black.pgm"), "image", "no free space"));
  WriteText(dir_ / "grey.pgm", Pgm5(4, 4, std::vector<uint8_t>(16, 205)));  // all unknown: not floor
  EXPECT_TRUE(Fails(RosYaml("grey.pgm"), "image", "no free space"));
}

TEST_F(BadRosMap, DockInsideAnObstacleOrOffTheMap) {
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "dock: [0.05, 0.5, 0]\n"), "dock", "inside an obstacle"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "dock: [0.2, 0.5, 0]\n"), "dock", "inside an obstacle"));  // too close
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "dock: [5.0, 0.5, 0]\n"), "dock", "off the map"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 0.6, 0.6], z: [0, 0.5]}\n"
                                        "dock: [0.5, 0.5, 0]\n"),
                    "dock", "inside an obstacle"));
  // A table top above the robot does not block the dock; its legs are far enough.
  const std::string ok = WriteText(dir_ / "ok.yaml", RosYaml("room.pgm", "furniture:\n  - {name: t, rect: [0.15, 0.15, "
                                                                          "0.85, 0.85], z: [0.7, 0.74], legs: {size: 0.03, inset: 0}}\n"
                                                                          "dock: [0.5, 0.5, 0]\n"));
  EXPECT_NO_THROW(LoadFloorPlan(ok));
}

TEST_F(BadRosMap, BadFurniture) {
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 0.6, 0.6], z: [0.5, 0.2]}\n"),
                    "furniture[0].z", "z_min < z_max"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 0.6, 0.6], height: 1}\n"),
                    "furniture[0].height", "unknown key"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 3.0, 0.6], z: [0, 1]}\n"),
                    "furniture[0]", "off the map"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.6, 0.4, 0.4, 0.6], z: [0, 1]}\n"),
                    "furniture[0].rect", "x_min < x_max"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 0.6, 0.6], z: [0, 1], "
                                        "polygon: [[0, 0], [1, 0], [1, 1]]}\n"),
                    "furniture[0]", "exactly one of rect"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: t, rect: [0.4, 0.4, 0.5, 0.5], z: [0.7, 0.75], "
                                        "legs: {size: 0.05, inset: 0.01}}\n"),
                    "furniture[0].legs", "do not fit"));
  EXPECT_TRUE(Fails(RosYaml("room.pgm", "furniture:\n  - {name: b, rect: [0.4, 0.4, 0.6, 0.6], z: [0, 9]}\n"),
                    "furniture[0].z[1]", "allowed [0, 2.5]"));
}

TEST(BadVectorPlan, StructureErrorsNameTheField) {
  const auto dir = ScratchDir();
  auto fails = [&](const std::string& yaml, const std::string& field, const std::string& what) {
    const std::string path = WriteText(dir / "plan.yaml", yaml);
    return ThrowsInputError([&] { LoadFloorPlan(path); }, path, field, what);
  };
  EXPECT_TRUE(fails("rooms: []\n", "rooms", "non-empty"));
  EXPECT_TRUE(fails("rooms:\n  - {rect: [0, 0, 2, 2]}\n", "rooms[0].name", "missing"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, rect: [0, 0, 2, 2]}\nresolution: 0.05\n", "resolution", "allowed [0.002, 0.02]"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, rect: [0, 0, 2, 2]}\ndoor:\n  - {rect: [0, 0, 1, 1]}\n", "door", "unknown key"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, polygon: [[0, 0], [1, 1], [2, 2]]}\n", "rooms[0].polygon", "zero area"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, rect: [0, 0, 2, 2]}\nwalls:\n  - {from: [0, 0], to: [0, 0]}\n", "walls[0]",
                    "same point"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, rect: [0, 0, 2, 2]}\ndock: [0.1, 1.0, 0]\n", "dock", "inside an obstacle"));
  EXPECT_TRUE(fails("rooms:\n  - {name: a, rect: [0, 0, 2, 2]}\nimage: x.png\n", "rooms", "not both"));
  EXPECT_TRUE(fails("name: nothing\n", "image", "rooms"));
}

TEST(BadHouseExpo, MalformedOrMissingVerts) {
  const auto dir = ScratchDir();
  const std::string bad = WriteText(dir / "bad.json", "{\"verts\": [[0, 0], [1, 0]");
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(bad); }, bad, "", "malformed JSON"));
  const std::string none = WriteText(dir / "none.json", "{\"id\": \"x\"}");
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(none); }, none, "verts", "missing"));
  const std::string typo = WriteText(dir / "typo.json", "{\"vertz\": []}");
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(typo); }, typo, "vertz", "unknown key"));
  const std::string pt = WriteText(dir / "pt.json", "{\"verts\": [[0, 0], [1, 0], [1]]}");
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(pt); }, pt, "verts[2]", "[x, y]"));
}

TEST(BadPlainImage, NeedsAResolutionAndFreeSpace) {
  const auto dir = ScratchDir();
  const std::string img = WriteText(dir / "plan.pgm", Pgm5(3, 3, std::vector<uint8_t>(9, 255)));
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(img); }, img, "--resolution", "allowed (0, 10]"));
  PlanImportOptions o;
  o.resolution = 0.05;
  EXPECT_NO_THROW(LoadFloorPlan(img, o));
  const std::string dark = WriteText(dir / "dark.pgm", Pgm5(3, 3, std::vector<uint8_t>(9, 240)));
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(dark, o); }, dark, "--free-above", "no free space"));
  const std::string other = WriteText(dir / "plan.txt", "x");
  EXPECT_TRUE(ThrowsInputError([&] { LoadFloorPlan(other, o); }, other, "", "unknown plan format"));
}

}  // namespace
}  // namespace meander::world
