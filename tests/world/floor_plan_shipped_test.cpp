// Every plan and map the project ships loads, and the authored ones are what their comments say:
// sizes, floor areas, doors the robot fits through, a dock, every room reachable from the dock.

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <filesystem>

#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> YamlFilesIn(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(MEANDER_SOURCE_DIR) / folder))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

double FloorArea(const FloorPlan& p) {
  return double(CountFreeCells(p)) * p.grid.resolution * p.grid.resolution;
}

// Share of the cells the robot can stand on (nothing below its 0.1 m top) that are 4-connected to
// the dock: 1.0 when every room is reachable through its doors.
double ReachableShare(const FloorPlan& p) {
  const GridGeometry& g = p.grid;
  std::vector<uint8_t> seen(g.size(), 0);
  int col = 0, row = 0;
  if (!p.dock || !g.CellOf(p.dock->x, p.dock->y, &col, &row)) return 0.0;
  std::deque<std::pair<int, int>> q{{col, row}};
  seen[g.Index(col, row)] = 1;
  size_t reached = 0, open = 0;
  for (size_t i = 0; i < g.size(); ++i) open += !p.BlocksBelow(i, 0.1);
  while (!q.empty()) {
    auto [c, r] = q.front();
    q.pop_front();
    ++reached;
    const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nc = c + dc[k], nr = r + dr[k];
      if (!g.Contains(nc, nr)) continue;
      const size_t j = g.Index(nc, nr);
      if (seen[j] || p.BlocksBelow(j, 0.1)) continue;
      seen[j] = 1;
      q.emplace_back(nc, nr);
    }
  }
  return double(reached) / double(open);
}

// Cells where the robot's centre can be (no blocking cell within its radius, paper §5.1: 0.165 m),
// and the share of them reachable from the dock by moving between neighbouring such cells: the
// robot's configuration space. Doors must be wide enough and not blocked by furniture.
double RobotReachableShare(const FloorPlan& p, double radius, size_t* largest_pocket) {
  const GridGeometry& g = p.grid;
  std::vector<uint8_t> placeable(g.size(), 1);
  const int k = static_cast<int>(std::ceil(radius / g.resolution));
  std::vector<std::pair<int, int>> disk;
  for (int dr = -k; dr <= k; ++dr)
    for (int dc = -k; dc <= k; ++dc)
      if (std::hypot(dc, dr) * g.resolution < radius + 0.5 * g.resolution) disk.emplace_back(dc, dr);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      if (!p.BlocksBelow(g.Index(c, r), 0.1)) continue;
      bool border = false;  // only obstacle cells next to open floor matter
      for (int d = 0; d < 4 && !border; ++d) {
        const int nc = c + (d == 0) - (d == 1), nr = r + (d == 2) - (d == 3);
        border = g.Contains(nc, nr) && !p.BlocksBelow(g.Index(nc, nr), 0.1);
      }
      if (!border) {
        placeable[g.Index(c, r)] = 0;
        continue;
      }
      for (auto [dc, dr] : disk)
        if (g.Contains(c + dc, r + dr)) placeable[g.Index(c + dc, r + dr)] = 0;
    }
  }
  std::vector<int> label(g.size(), -1);
  std::vector<size_t> sizes;
  for (size_t start = 0; start < g.size(); ++start) {
    if (!placeable[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    std::deque<size_t> q{start};
    label[start] = id;
    while (!q.empty()) {
      const size_t i = q.front();
      q.pop_front();
      ++sizes[id];
      const int c = static_cast<int>(i % g.width), r = static_cast<int>(i / g.width);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          if (!g.Contains(c + dc, r + dr)) continue;
          const size_t j = g.Index(c + dc, r + dr);
          if (placeable[j] && label[j] < 0) {
            label[j] = id;
            q.push_back(j);
          }
        }
    }
  }
  int col = 0, row = 0;
  if (!p.dock || !g.CellOf(p.dock->x, p.dock->y, &col, &row) || label[g.Index(col, row)] < 0) return 0.0;
  const int dock_id = label[g.Index(col, row)];
  size_t total = 0;
  *largest_pocket = 0;
  for (size_t id = 0; id < sizes.size(); ++id) {
    total += sizes[id];
    if (int(id) != dock_id) *largest_pocket = std::max(*largest_pocket, sizes[id]);
  }
  return double(sizes[dock_id]) / double(total);
}

TEST(ShippedPlans, TheRobotCanDriveFromTheDockIntoEveryRoom) {
  for (const std::string& path : YamlFilesIn("floorplans")) {
    SCOPED_TRACE(path);
    const FloorPlan p = LoadFloorPlan(path);
    size_t pocket = 0;
    const double share = RobotReachableShare(p, 0.165, &pocket);
    // Only small pockets (under a table ringed by chairs) may be cut off: no room is.
    EXPECT_GT(share, 0.99);
    EXPECT_LT(double(pocket) * p.grid.resolution * p.grid.resolution, 0.1) << "m² cut off from the dock";
  }
}

TEST(ShippedPlans, EveryFloorPlanAndMapLoads) {
  size_t n = 0;
  for (const std::string folder : {"floorplans", "maps"}) {
    for (const std::string& path : YamlFilesIn(folder)) {
      SCOPED_TRACE(path);
      FloorPlan p;
      ASSERT_NO_THROW(p = LoadFloorPlan(path));
      EXPECT_GT(CountFreeCells(p), 0u);
      EXPECT_EQ(p.span_begin.size(), p.grid.size() + 1);
      ++n;
    }
  }
  EXPECT_GE(n, 7u);  // five authored plans and at least one map besides the converted one
}

TEST(ShippedPlans, AuthoredPlansAreFineEnoughAndHaveADockWithEveryRoomReachable) {
  for (const std::string& path : YamlFilesIn("floorplans")) {
    SCOPED_TRACE(path);
    const FloorPlan p = LoadFloorPlan(path);
    EXPECT_LE(p.grid.resolution, 0.02 + 1e-12);
    ASSERT_TRUE(p.dock.has_value());
    EXPECT_GT(ReachableShare(p), 0.995);
  }
}

TEST(ShippedPlans, PaperRoomsHaveThePapersDimensions) {
  const FloorPlan tex = LoadFloorPlan(MEANDER_SOURCE_DIR "/floorplans/paper_texture_room.yaml");
  EXPECT_EQ(CountFreeCells(tex), 455u * 255u);  // 4.55 m x 2.55 m at 0.01 m, exactly
  EXPECT_DOUBLE_EQ(tex.wall_height, 8.0);
  EXPECT_NEAR(tex.dock->x, 0.3, 1e-12);
  EXPECT_NEAR(tex.dock->y, 0.3, 1e-12);
  const FloorPlan lab = LoadFloorPlan(MEANDER_SOURCE_DIR "/floorplans/paper_lab_room.yaml");
  EXPECT_EQ(CountFreeCells(lab), 420u * 265u);  // 8.4 m x 5.3 m at 0.02 m
  EXPECT_DOUBLE_EQ(lab.wall_height, 2.8);
}

TEST(ShippedPlans, ApartmentsHaveTheirAdvertisedSizes) {
  struct Expect {
    const char* file;
    double lo, hi;
  };
  for (const Expect& e : {Expect{"studio", 27, 33}, Expect{"apartment_a", 55, 66}, Expect{"family_apartment", 90, 105}}) {
    SCOPED_TRACE(e.file);
    const FloorPlan p = LoadFloorPlan(std::string(MEANDER_SOURCE_DIR) + "/floorplans/" + e.file + ".yaml");
    EXPECT_GE(FloorArea(p), e.lo);
    EXPECT_LE(FloorArea(p), e.hi);
    EXPECT_DOUBLE_EQ(p.wall_height, 2.5);
    // Furniture of every kind the issue asks for: legs (tables, chairs) and solid pieces.
    size_t legs = 0, tops = 0, solid = 0;
    for (const auto& f : p.furniture) {
      legs += f.name.find("/leg") != std::string::npos;
      tops += f.z_min >= 0.1;
      solid += f.z_min == 0.0 && f.name.find("/leg") == std::string::npos;
    }
    EXPECT_GE(legs, 12u);
    EXPECT_GE(tops, 3u);
    EXPECT_GE(solid, 5u);
  }
}

TEST(ShippedPlans, ConvertedMapMatchesItsVectorPlan) {
  const FloorPlan v = LoadFloorPlan(MEANDER_SOURCE_DIR "/floorplans/apartment_a.yaml");
  const FloorPlan m = LoadFloorPlan(MEANDER_SOURCE_DIR "/maps/apartment_a.yaml");
  ASSERT_EQ(v.grid.width, m.grid.width);
  ASSERT_EQ(v.grid.height, m.grid.height);
  EXPECT_EQ(v.cells, m.cells);
  ASSERT_EQ(v.span_begin, m.span_begin);
  ASSERT_EQ(v.span_data.size(), m.span_data.size());
  for (size_t i = 0; i < v.span_data.size(); ++i) {
    EXPECT_EQ(v.span_data[i].z_min, m.span_data[i].z_min);
    EXPECT_EQ(v.span_data[i].z_max, m.span_data[i].z_max);
  }
  ASSERT_TRUE(m.dock.has_value());
  EXPECT_DOUBLE_EQ(m.dock->x, v.dock->x);
}

}  // namespace
}  // namespace meander::world
