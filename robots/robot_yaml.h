// Loads a RobotDescription from a robot YAML file (robots/*.yaml), validating every key.
// Source: dsloc robot schema, documented in robots/README.md.
#pragma once

#include <string>

#include "core/io/yaml_map.h"
#include "robots/robot_description.h"

namespace dsloc {

RobotDescription LoadRobot(const std::string& path);
RobotDescription ReadRobot(YamlMap& m);
LaserMount ReadLaserMount(YamlMap& m);

}  // namespace dsloc
