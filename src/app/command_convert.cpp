// `meander convert PLAN --out DIR_or_file.yaml`: any plan (ROS map, vector plan, HouseExpo, image)
// written as a ROS map_server YAML + image with meander's extension keys.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/io/atomic_file.hpp"
#include "meander/world/floor_plan_writer.hpp"
#include "plan_argument.hpp"

namespace meander::app {

void RegisterConvertCommand(CLI::App& app) {
  auto plan_arg = std::make_shared<PlanArgument>();
  auto flags = std::make_shared<CommonFlags>();
  auto write = std::make_shared<world::PlanWriteOptions>();
  CLI::App* cmd = app.add_subcommand("convert", "Write any floor plan as a ROS map_server YAML + image (with meander's keys)");
  AddPlanArgument(cmd, *plan_arg);
  AddOutFlag(cmd, *flags, true, "Output: a .yaml file (image beside it), or a folder (gets <plan name>.yaml)");
  cmd->add_option("--format", write->image_format, "Image format of the map")
      ->check(CLI::IsMember({"png", "pgm"}))
      ->capture_default_str();
  cmd->callback([plan_arg, flags, write]() {
    // Load (and so validate) everything before anything is written.
    const world::FloorPlan plan = LoadPlanArgument(*plan_arg);
    std::filesystem::path out(flags->out);
    if (out.extension() != ".yaml") {
      io::EnsureDirectory(out.string());
      std::string stem = plan.name.empty() ? std::filesystem::path(plan_arg->path).stem().string() : plan.name;
      for (char& c : stem)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
      out /= stem + ".yaml";
    } else if (out.has_parent_path()) {
      io::EnsureDirectory(out.parent_path().string());
    }
    const std::string image = world::WriteFloorPlan(plan, out.string(), *write);
    std::printf("wrote %s and %s\n", out.string().c_str(), image.c_str());
  });
}

}  // namespace meander::app
