// `meander config --dump`: the full effective configuration (defaults, file, overrides).

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "common_flags.hpp"
#include "meander/io/config_loader.hpp"

namespace meander::app {

void RegisterConfigCommand(CLI::App& app) {
  auto flags = std::make_shared<CommonFlags>();
  auto dump = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("config", "Show the effective configuration");
  AddConfigFlags(cmd, *flags);
  cmd->add_flag("--dump", *dump, "Print every option with its value, documentation and range");
  cmd->callback([flags, dump]() {
    AppConfig config = LoadAppConfig(*flags);
    // Without --dump there is nothing else to do yet; dumping is the default action.
    std::fputs(io::DumpConfig(config.Sections()).c_str(), stdout);
  });
}

}  // namespace meander::app
