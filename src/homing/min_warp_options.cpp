#include "meander/homing/min_warp_options.hpp"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "meander/core/error.hpp"

namespace meander::homing {
namespace {

std::vector<double> ParseList(const std::string& text, const char* field) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const char* begin = item.c_str();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    while (end && (*end == ' ' || *end == '\t')) ++end;
    if (end == begin || errno != 0 || (end && *end != '\0'))
      throw InputError("minwarp", field, "'" + item + "' is not a number (a comma-separated list of numbers)");
    values.push_back(v);
  }
  if (values.empty()) throw InputError("minwarp", field, "empty list");
  return values;
}

}  // namespace

ScaleSet ParseScaleSet(const MinWarpOptions& options) {
  ScaleSet set{ParseList(options.scales, "scales"), ParseList(options.thresholds, "thresholds")};
  if (set.scales.size() > 32) throw InputError("minwarp", "scales", "at most 32 scale factors");
  if (set.thresholds.size() != set.scales.size() + 1)
    throw InputError("minwarp", "thresholds",
                     "needs exactly one more value than scales (" + std::to_string(set.scales.size() + 1) + ")");
  for (size_t k = 0; k < set.scales.size(); ++k) {
    if (!(set.scales[k] >= 0.1 && set.scales[k] <= 10.0))
      throw InputError("minwarp", "scales", "scale factors must lie in [0.1, 10]");
    if (k > 0 && !(set.scales[k] > set.scales[k - 1]))
      throw InputError("minwarp", "scales", "scale factors must be strictly ascending");
  }
  for (size_t k = 0; k < set.thresholds.size(); ++k) {
    if (!(set.thresholds[k] >= 0.0)) throw InputError("minwarp", "thresholds", "thresholds must be >= 0");
    if (k > 0 && !(set.thresholds[k] > set.thresholds[k - 1]))
      throw InputError("minwarp", "thresholds", "thresholds must be strictly ascending");
  }
  return set;
}

}  // namespace meander::homing
