// `meander render PLAN --pose x,y,theta --out view.png`: the panoramic camera's view from a pose
// (DESIGN.md §3; paper §5.5), as an 8-bit grey PNG in the project's image convention.
// Without --pose the plan's dock is used. --scale enlarges the picture (nearest neighbour) for
// people to look at; the homing methods read the unscaled image.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/core/error.hpp"
#include "meander/io/image_io.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "plan_argument.hpp"

namespace meander::app {
namespace {

// "x,y,theta" in metres and radians.
Pose2 ParsePose(const std::string& text) {
  double v[3] = {0, 0, 0};
  size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t end = i < 2 ? text.find(',', pos) : text.size();
    if (end == std::string::npos) break;
    const char* b = text.data() + pos;
    const char* e = text.data() + end;
    const auto r = std::from_chars(b, e, v[i]);
    if (b == e || r.ec != std::errc() || r.ptr != e || !std::isfinite(v[i]))
      throw InputError("command line", "--pose", "expected x,y,theta (metres, metres, radians), got '" + text + "'");
    pos = end + 1;
    if (i == 2) return {v[0], v[1], WrapAngle(v[2])};
  }
  throw InputError("command line", "--pose", "expected x,y,theta (metres, metres, radians), got '" + text + "'");
}

io::GrayImage ToGray(const Panorama& p, int scale) {
  io::GrayImage g{p.width * scale, p.height * scale, {}};
  g.pixels.resize(size_t(g.width) * g.height);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      g.pixels[size_t(r) * g.width + c] =
          static_cast<uint8_t>(std::clamp(std::lround(p.at(r / scale, c / scale)), 0L, 255L));
  return g;
}

}  // namespace

void RegisterRenderCommand(CLI::App& app) {
  auto plan_arg = std::make_shared<PlanArgument>();
  auto flags = std::make_shared<CommonFlags>();
  auto pose_text = std::make_shared<std::string>();
  auto width = std::make_shared<int>(0);
  auto height = std::make_shared<int>(0);
  auto scale = std::make_shared<int>(1);
  CLI::App* cmd = app.add_subcommand("render", "Render the panoramic camera's view (PNG) from a pose in a plan");
  AddPlanArgument(cmd, *plan_arg);
  AddConfigFlags(cmd, *flags);
  AddOutFlag(cmd, *flags, true, "Output PNG");
  cmd->add_option("--pose", *pose_text, "Camera pose x,y,theta [m, m, rad]; default: the plan's dock");
  cmd->add_option("--width", *width, "Image columns over 360 deg (overrides renderer.width)")->check(CLI::Range(8, 3600));
  cmd->add_option("--height", *height, "Image rows of 1 deg (overrides renderer.height)")->check(CLI::Range(1, 89));
  cmd->add_option("--scale", *scale, "Enlarge the PNG by this factor, nearest neighbour (for viewing)")
      ->check(CLI::Range(1, 16));
  cmd->callback([=]() {
    AppConfig config = LoadAppConfig(*flags);
    world::RendererOptions options = config.renderer;
    if (*width > 0) options.width = *width;
    if (*height > 0) options.height = *height;
    options.camera_height = config.robot.camera_height;
    const world::FloorPlan plan = LoadPlanArgument(*plan_arg, config.robot);
    Pose2 pose;
    if (!pose_text->empty()) {
      pose = ParsePose(*pose_text);
    } else if (plan.dock) {
      pose = *plan.dock;
    } else {
      throw InputError(plan_arg->path, "dock", "the plan has no dock; give the pose with --pose x,y,theta");
    }
    int col = 0, row = 0;
    if (!plan.grid.CellOf(pose.x, pose.y, &col, &row))
      throw InputError("command line", "--pose",
                       "position (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) + ") is off the map [" +
                           std::to_string(plan.grid.origin_x) + ", " + std::to_string(plan.grid.x_max()) + "] x [" +
                           std::to_string(plan.grid.origin_y) + ", " + std::to_string(plan.grid.y_max()) + "]");
    if (plan.cells[plan.grid.Index(col, row)] != world::CellClass::kFree)
      throw InputError("command line", "--pose", "position is inside a wall or unknown space, not on the floor");
    const Panorama view = world::PanoramicRenderer(plan, options).Render(pose);
    io::WriteGrayPng(ToGray(view, *scale), flags->out);
    std::printf("rendered %dx%d view of %s from (%g, %g, %g), wrote %s\n", view.width, view.height,
                plan.name.c_str(), pose.x, pose.y, pose.theta, flags->out.c_str());
  });
}

}  // namespace meander::app
