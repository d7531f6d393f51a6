#include "common_flags.hpp"

#include "meander/io/config_loader.hpp"

namespace meander::app {

void AddConfigFlags(CLI::App* cmd, CommonFlags& flags) {
  cmd->add_option("--config", flags.config_file, "YAML configuration file (see `meander config --dump`)");
  cmd->add_option("--set", flags.sets, "Override one option: section.key=value (repeatable)");
}

void AddSeedFlag(CLI::App* cmd, CommonFlags& flags) {
  cmd->add_option("--seed", flags.seed, "Seed of all random streams (same seed, same output bytes)")
      ->capture_default_str();
}

void AddOutFlag(CLI::App* cmd, CommonFlags& flags, bool required, const std::string& what) {
  auto* opt = cmd->add_option("--out", flags.out, what);
  if (required) opt->required();
}

AppConfig LoadAppConfig(const CommonFlags& flags) {
  AppConfig config;
  auto sections = config.Sections();
  if (!flags.config_file.empty()) io::ApplyConfigFile(flags.config_file, sections);
  for (const auto& s : flags.sets) io::ApplyConfigOverride(s, sections);
  return config;
}

}  // namespace meander::app
