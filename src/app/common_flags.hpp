#pragma once
// Flags shared by the subcommands: --config, --set, --seed, --out.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "app_config.hpp"

namespace meander::app {

struct CommonFlags {
  std::string config_file;        // YAML configuration, sections as in `meander config --dump`
  std::vector<std::string> sets;  // section.key=value overrides, applied after the file
  uint64_t seed = 1;
  std::string out;
};

// Adds --config and --set (every command that has options); --seed and --out when asked.
void AddConfigFlags(CLI::App* cmd, CommonFlags& flags);
void AddSeedFlag(CLI::App* cmd, CommonFlags& flags);
void AddOutFlag(CLI::App* cmd, CommonFlags& flags, bool required, const std::string& what);

// Defaults, then the file, then the overrides. Throws InputError.
AppConfig LoadAppConfig(const CommonFlags& flags);

}  // namespace meander::app
