// The simulation part of a scenario file: world, robot, start pose, pedestrians, motion script,
// seed, duration. Later scenario kinds read these keys through ReadSimSection and add their own.
// Source: dsloc scenario schema (scenarios/README.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/yaml_map.h"
#include "scenarios/motion_script.h"
#include "scenarios/yaml_patch.h"
#include "sim/simulation.h"

namespace dsloc {

// Caps on what drives a run's time and memory: the simulated duration and the walkers.
inline constexpr double kMaxDurationSeconds = 3600.0;
inline constexpr std::int64_t kMaxWalkers = 500;

// Empty when `seconds` is a usable duration at `physics_hz` (finite, > 0, within the cap, at
// least one tick); else what is expected (for the YAML key and the --duration flags).
std::string DurationProblem(double seconds, int physics_hz);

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
// Every file the scenario read: itself, its world, its robot and the world's bitmap map files
// (for the rule that an output never replaces an input).
std::vector<std::string> SimScenarioFiles(const SimScenario& s);

}  // namespace dsloc
