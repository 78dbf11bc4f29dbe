// Values written into a YAML document before the strict readers take it, so that a changed value
// meets exactly the rules and messages of the file's own loader (a sweep's scenario parameters).
// Source: yaml-cpp 0.7 node API; dsloc scenario schema (scenarios/README.md).
#pragma once

#include <string>
#include <vector>

#include "core/io/yaml_map.h"

namespace dsloc {

// One value: a dotted key path ("duration", "odometry.slip_k"), where "name[*]" walks every
// element of the list `name` ("lasers[*].noise_sd"); `value` is the scalar's text. Missing
// mappings on the way are created; a missing list sets nothing.
struct YamlSet {
  std::string path;
  std::string value;
};
using YamlPatch = std::vector<YamlSet>;

void ApplyYamlPatch(YAML::Node root, const YamlPatch& patch);
// The file read as YamlMap::LoadFile reads it (same errors), with the patch applied.
YamlMap LoadPatchedYaml(const std::string& file, const YamlPatch& patch);

}  // namespace dsloc
