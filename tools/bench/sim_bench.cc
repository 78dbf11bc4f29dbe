// Benchmark: one simulated second of the exhibition hall with 0-500 walking pedestrians and
// Jinny's 181-beam LRF at 10 Hz (figures and the scaling plot in PERFORMANCE.md).
// Source: dsloc benchmarks (Google Benchmark).
#include <benchmark/benchmark.h>

#include <memory>

#include "robots/robot_yaml.h"
#include "sim/simulation.h"
#include "sim/world_yaml.h"

namespace dsloc {
namespace {

SimConfig HallWith(int pedestrians) {
  SimConfig c;
  c.world = LoadWorld(DSLOC_SOURCE_DIR "/sim/worlds/exhibition_hall.yaml");
  c.robot = LoadRobot(DSLOC_SOURCE_DIR "/robots/jinny.yaml");
  c.start = {4.0, 6.5, 1.5707963};
  c.seed = 1;
  // Walkers on loops along both long sides and across the middle of the hall; each further
  // hundred starts 0.16 m to the side of the one before.
  for (int i = 0; i < pedestrians; ++i) {
    WalkerSpec w;
    const double lane = 1.2 + 7.6 * ((i * 37) % 100) / 100.0 + 0.16 * (i / 100);
    const double y0 = 1.5 + 32.0 * ((i * 53) % 100) / 100.0;
    w.start = {lane, y0};
    w.route = {{lane, 33.5}, {10.0 - lane, 33.5}, {10.0 - lane, 1.5}, {lane, 1.5}};
    c.crowd.walkers.push_back(w);
  }
  return c;
}

void BM_HallOneSimSecond(benchmark::State& state) {
  auto sim = std::make_unique<Simulation>(HallWith(static_cast<int>(state.range(0))));
  sim->Command({0.3, 0.0, 0.1});
  for (int i = 0; i < 200; ++i) sim->Step();  // everyone spawned and walking
  std::int64_t scans = 0;
  for (auto _ : state) {
    for (int i = 0; i < sim->physics_hz(); ++i)
      scans += static_cast<std::int64_t>(sim->Step().size());
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["pedestrians"] = sim->crowd().ActiveCount();
  state.counters["scans_per_sim_s"] =
      static_cast<double>(scans) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_HallOneSimSecond)
    ->Arg(0)
    ->Arg(10)
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dsloc

BENCHMARK_MAIN();
