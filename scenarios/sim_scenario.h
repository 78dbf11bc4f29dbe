// The simulation part of a scenario file: world, robot, start pose, pedestrians, motion script,
// seed, duration. Later scenario kinds read these keys through ReadSimSection and add their own.
// Source: dsloc scenario schema (scenarios/README.md).
#pragma once

#include <string>

#include "core/io/yaml_map.h"
#include "scenarios/motion_script.h"
#include "scenarios/yaml_patch.h"
#include "sim/simulation.h"

namespace dsloc {

struct SimScenario {
  std::string file;
  std::string world_file;
  std::string robot_file;
  SimConfig config;
  MotionScript motion;
  double duration = 10.0;  // s
};

// Reads the simulation keys of a scenario mapping (the caller calls Finish afterwards);
// `robot_patch` is written into the robot file before it is read.
SimScenario ReadSimSection(YamlMap& m, const YamlPatch& robot_patch = {});
// A file holding only the simulation keys (dsloc sim).
SimScenario LoadSimScenario(const std::string& path);
CrowdSpec ReadCrowd(YamlMap m);

}  // namespace dsloc
