// `meander show PLAN --out plan.png`: the floor plan as a picture (floor, walls, furniture shaded by
// height, dock), and a one-paragraph summary on stdout.

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/world/floor_plan_builder.hpp"
#include "meander/world/floor_plan_drawing.hpp"
#include "plan_argument.hpp"

namespace meander::app {

void RegisterShowCommand(CLI::App& app) {
  auto plan_arg = std::make_shared<PlanArgument>();
  auto flags = std::make_shared<CommonFlags>();
  auto draw = std::make_shared<world::PlanDrawOptions>();
  CLI::App* cmd = app.add_subcommand("show", "Draw a floor plan (floor, walls, furniture by height, dock) as a PNG");
  AddPlanArgument(cmd, *plan_arg);
  AddOutFlag(cmd, *flags, true, "Output PNG");
  cmd->add_option("--px-per-metre", draw->px_per_metre, "Picture scale; 0 = one pixel per cell within [20, 100]")
      ->check(CLI::Range(0.0, 400.0));
  cmd->callback([plan_arg, flags, draw]() {
    const world::FloorPlan plan = LoadPlanArgument(*plan_arg);
    world::DrawFloorPlan(plan, *draw).SavePng(flags->out);
    const auto& g = plan.grid;
    std::printf("%s: %d x %d cells of %g m, origin (%g, %g), floor %.2f m^2, walls %.2f m high, %zu furniture pieces",
                plan.name.c_str(), g.width, g.height, g.resolution, g.origin_x, g.origin_y,
                double(world::CountFreeCells(plan)) * g.resolution * g.resolution, plan.wall_height,
                plan.furniture.size());
    if (plan.dock) std::printf(", dock (%g, %g, %g)", plan.dock->x, plan.dock->y, plan.dock->theta);
    std::printf("\nwrote %s\n", flags->out.c_str());
  });
}

}  // namespace meander::app
