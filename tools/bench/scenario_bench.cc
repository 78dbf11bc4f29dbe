// Benchmark: the whole fig6_global_to_local run headless (sim + localizer + net + behaviours),
// reported as simulated seconds per wall second (figures in PERFORMANCE.md).
// Source: dsloc benchmarks (Google Benchmark).
#include <benchmark/benchmark.h>

#include "scenarios/closed_loop.h"

namespace dsloc {
namespace {

void BM_Fig6GlobalToLocal(benchmark::State& state) {
  const RunScenario s =
      LoadRunScenario(DSLOC_SOURCE_DIR "/scenarios/paper/fig6_global_to_local.yaml");
  double simulated = 0.0;
  for (auto _ : state) {
    const RunResult r = RunClosedLoop(s);
    simulated += r.sim_seconds;
    benchmark::DoNotOptimize(r.trace_hash);
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fig6GlobalToLocal)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
}  // namespace dsloc

BENCHMARK_MAIN();
