#pragma once
// Numbers in the texts a person reads (summaries, messages): fixed decimals.

#include <cstdio>
#include <string>

namespace meander::app {

inline std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace meander::app
