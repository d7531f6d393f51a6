// Min-warping on views from the world's renderer in the paper's texture room (§8.3), against
// the true home vector and compass. The many-pair version is bench/homing/min_warp_accuracy.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"
#include "meander/homing/min_warp_homing.hpp"
#include "meander/world/floor_plan_loader.hpp"
#include "meander/world/panoramic_renderer.hpp"

namespace meander::homing {
namespace {

TEST(MinWarpRendered, TextureRoomPairsMatchTheGeometry) {
  const std::string path = std::string(MEANDER_SOURCE_DIR) + "/floorplans/paper_texture_room.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const world::FloorPlan plan = world::LoadFloorPlan(path);
  world::RendererOptions ro;  // 360x30, as in §8.4 (the cheaper of the paper's sizes)
  const world::PanoramicRenderer renderer(plan, ro);
  MinWarpHoming homing{MinWarpOptions{}};
  Rng rng = Rng::ForPurpose(4, "rendered-pairs");
  std::vector<double> eh, ec;
  for (int k = 0; k < 6; ++k) {
    // Positions at least 0.5 m from the walls of the 4.55 x 2.55 m room, 0.2-0.6 m apart.
    const Pose2 s(rng.Uniform(0.8, 3.75), rng.Uniform(0.8, 1.75), rng.Uniform(-kPi, kPi));
    const double d = rng.Uniform(0.2, 0.6), a = rng.Uniform(-kPi, kPi);
    const Pose2 c(std::clamp(s.x + d * std::cos(a), 0.5, 4.05), std::clamp(s.y + d * std::sin(a), 0.5, 2.05),
                  rng.Uniform(-kPi, kPi));
    const double true_home = WrapAngle(std::atan2(s.y - c.y, s.x - c.x) - c.theta);
    const double true_compass = WrapAngle(s.theta - c.theta);
    const View vs{2 * k, 0.0, std::make_shared<Panorama>(renderer.Render(s))};
    const View vc{2 * k + 1, 0.0, std::make_shared<Panorama>(renderer.Render(c))};
    // The particle filter's prediction would be off by a little; the window is ±π/4.
    const HomingMeasurement m = homing.Home(vs, vc, HomingPrediction{true_home - 0.2, true_compass + 0.15});
    ASSERT_TRUE(m.valid);
    eh.push_back(std::abs(AngleDiff(m.home_angle, true_home)));
    ec.push_back(std::abs(AngleDiff(m.compass, true_compass)));
  }
  std::sort(eh.begin(), eh.end());
  std::sort(ec.begin(), ec.end());
  EXPECT_LT(0.5 * (eh[2] + eh[3]), 0.1) << "median home-vector error [rad]";
  EXPECT_LT(0.5 * (ec[2] + ec[3]), 0.05) << "median compass error [rad]";
}

}  // namespace
}  // namespace meander::homing
