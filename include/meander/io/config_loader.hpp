#pragma once
// Strict configuration (STYLE.md: every key used exactly once, a typo fails loudly).
//
// A configuration file is YAML with one mapping per section:
//   filter:
//     num_particles: 100
//     k_odo: 0.006
// An unknown section or key, a wrong type or a value out of range is an InputError naming the
// file, the key (section.key) and the allowed range.

#include <string>
#include <vector>

#include "meander/core/options.hpp"

namespace meander::io {

// Applies a YAML file to the sections. Throws InputError.
void ApplyConfigFile(const std::string& path, std::vector<OptionSection>& sections);

// Applies one "section.key=value" override (the command line's --set). Throws InputError.
void ApplyConfigOverride(const std::string& assignment, std::vector<OptionSection>& sections);

// The full effective configuration as YAML, each key with its documentation and range.
std::string DumpConfig(const std::vector<OptionSection>& sections);

}  // namespace meander::io
