// Loads a RobotDescription from a robot YAML file (robots/*.yaml), validating every key.
// Source: dsloc robot schema, documented in robots/README.md.
#pragma once

#include <string>

#include "core/io/yaml_map.h"
#include "robots/robot_description.h"

namespace dsloc {

// Caps on a robot file: the footprint's radius (m; no indoor robot is larger) and the beams of
// one laser scan (every beam is ray-cast each scan: it drives run time and memory).
inline constexpr double kMaxRobotRadius = 5.0;
inline constexpr int kMaxBeams = 3600;

RobotDescription LoadRobot(const std::string& path);
RobotDescription ReadRobot(YamlMap& m);
LaserMount ReadLaserMount(YamlMap& m);

}  // namespace dsloc
