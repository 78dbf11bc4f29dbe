// Fuzz target: the sweep spec reader (with the scenario, world and robot it loads) and the job
// list it plans. Source: dsloc sweep schema (scenarios/sweeps/README.md).
#include <cstddef>
#include <cstdint>

#include "scenarios/sweep/sweep_spec.h"
#include "tests/fuzz/fuzz_files.h"

// Input: sweep.yaml, scenario.yaml, world.yaml, robot.yaml, cut at kSeparator (seeds list
// scenario.yaml, which names world.yaml and robot.yaml).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto paths = dsloc::fuzz::WriteParts(
      data, size, {"sweep.yaml", "scenario.yaml", "world.yaml", "robot.yaml"});
  dsloc::fuzz::ExpectCleanOutcome([&] {
    const dsloc::SweepSpec spec = dsloc::LoadSweepSpec(paths[0]);
    (void)dsloc::ShardJobs(dsloc::PlanSweep(spec), 0, 2);
  });
  return 0;
}
