// Reads one number out of the flat JSON summaries the dsloc map/replay commands print.
// Source: dsloc CLI tests (`--json` output of tools/cmd_map.cc, tools/cmd_replay.cc).
#pragma once

#include <cstdlib>
#include <limits>
#include <string>

namespace dsloc::testing_cli {

// The number after "key": in `json`; NaN when absent or null.
inline double JsonNumber(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const auto at = json.find(k);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const char* p = json.c_str() + at + k.size();
  char* end = nullptr;
  const double v = std::strtod(p, &end);
  return end == p ? std::numeric_limits<double>::quiet_NaN() : v;
}

}  // namespace dsloc::testing_cli
