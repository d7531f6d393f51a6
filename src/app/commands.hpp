#pragma once
// One function per subcommand, each in its own command_<name>.cpp; main.cpp calls them all.

#include <CLI/CLI.hpp>

namespace meander::app {

void RegisterConfigCommand(CLI::App& app);
void RegisterPartCommand(CLI::App& app);
void RegisterSweepCommand(CLI::App& app);
void RegisterHomeCommand(CLI::App& app);
void RegisterShowCommand(CLI::App& app);
void RegisterConvertCommand(CLI::App& app);
void RegisterRenderCommand(CLI::App& app);
void RegisterCleanCommand(CLI::App& app);
void RegisterIdealCommand(CLI::App& app);

}  // namespace meander::app
