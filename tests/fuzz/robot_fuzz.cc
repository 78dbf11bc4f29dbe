// Fuzz target: the robot YAML loader. Source: dsloc robot schema (robots/README.md).
#include <cstddef>
#include <cstdint>

#include "robots/robot_yaml.h"
#include "tests/fuzz/fuzz_files.h"

// Input: robot.yaml.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(data, size, {"robot.yaml"});
  dsloc::fuzz::ExpectCleanOutcome([&] { dsloc::LoadRobot(paths[0]); });
  return 0;
}
