// Fuzz target: the scenario loaders (closed-loop and simulation-only) with their world, robot
// and bitmap map files. Source: dsloc scenario schema (scenarios/README.md).
#include <cstddef>
#include <cstdint>

#include "scenarios/run_scenario.h"
#include "scenarios/sim_scenario.h"
#include "tests/fuzz/fuzz_files.h"

// Input: scenario.yaml, world.yaml, robot.yaml, map.yaml, map.pgm, cut at kSeparator (seeds name
// the files so: world: world.yaml, robot: robot.yaml, bitmap map: map.yaml, image: map.pgm).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(
      data, size, {"scenario.yaml", "world.yaml", "robot.yaml", "map.yaml", "map.pgm"});
  dsloc::fuzz::ExpectCleanOutcome([&] {
    const dsloc::RunScenario s = dsloc::LoadRunScenario(paths[0]);
    dsloc::RequireExpectations(s);
  });
  dsloc::fuzz::ExpectCleanOutcome([&] { dsloc::LoadSimScenario(paths[0]); });
  return 0;
}
