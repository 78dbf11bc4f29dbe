// How a YAML node is named in an error message: its "line:col: " and a short form of its value.
// Source: yaml-cpp 0.7 node API (Mark, scalar, sequence, map); private to core/io.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace dsloc::io_internal {

// "line:col: " of n in its file (1-based), or "" when yaml-cpp has no position for it.
inline std::string Mark(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

// The node as an error shows it: a quoted scalar, "a list", "a mapping" or "nothing".
inline std::string Show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace dsloc::io_internal
