#pragma once
// The application's whole configuration: one options struct per module, each under its own
// YAML section. The app only wires modules together; the options and their defaults (the
// paper's values, § in the comments) live in the modules' headers.

#include <vector>

#include "meander/core/options.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/world/panoramic_renderer.hpp"
#include "meander/world/range_sensor.hpp"
#include "meander/homing/min_warp_options.hpp"

namespace meander::app {

struct AppConfig {
  // Add a module's options here and in Sections() below.
  RobotGeometry robot;
  world::RendererOptions renderer;
  world::RangeSensorOptions range;
  homing::MinWarpOptions minwarp;

  // The sections in a fixed order: the order of `meander config --dump`.
  std::vector<OptionSection> Sections() {
    std::vector<OptionSection> s;
    s.push_back(MakeOptionSection("robot", robot));
    s.push_back(MakeOptionSection("renderer", renderer));
    s.push_back(MakeOptionSection("range", range));
    s.push_back(MakeOptionSection("minwarp", minwarp));
    return s;
  }
};

}  // namespace meander::app
