// Loads a WorldDescription from a world YAML file (sim/worlds/*.yaml), validating every key.
// Source: dsloc world schema (sim/README.md).
#pragma once

#include <string>

#include "core/io/yaml_map.h"
#include "sim/world_description.h"

namespace dsloc {

WorldDescription LoadWorld(const std::string& path);

}  // namespace dsloc
