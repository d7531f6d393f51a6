// meander: simulate and plan the cleaning of a whole apartment by visual navigation
// (Möller et al. 2013). This file only wires the subcommands together.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "meander/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"meander — a cleaning robot that navigates by panoramic views and particle clouds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "meander 0.1.0");
  meander::app::RegisterConfigCommand(app);
  meander::app::RegisterPartCommand(app);
  meander::app::RegisterSweepCommand(app);
  meander::app::RegisterHomeCommand(app);
  meander::app::RegisterShowCommand(app);
  meander::app::RegisterConvertCommand(app);
  meander::app::RegisterRenderCommand(app);
  meander::app::RegisterCleanCommand(app);
  meander::app::RegisterIdealCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const meander::InputError& e) {
    std::fprintf(stderr, "meander: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meander: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
