// Benchmarks of map building: registration per scan as the reference grows (branch and bound vs
// the exhaustive search), the whole Intel and Freiburg 079 logs. Source: core/MAPPING.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/io/carmen_log.h"
#include "core/mapping/map_builder.h"
#include "core/mapping/scan_registration.h"

namespace dsloc {
namespace {

const CarmenLog& IntelLog() {
  static const CarmenLog log =
      ReadCarmenLog(std::string(DSLOC_DATASETS_DIR) + "/carmen/intel-corrected.log.gz");
  return log;
}

const CarmenLog& Freiburg079Log() {
  static const CarmenLog log =
      ReadCarmenLog(std::string(DSLOC_DATASETS_DIR) + "/carmen/freiburg-079-corrected.log.gz");
  return log;
}

bool HaveLogs(benchmark::State& state) {
  if (std::filesystem::exists(std::string(DSLOC_DATASETS_DIR) + "/carmen/intel-corrected.log.gz")) {
    return true;
  }
  state.SkipWithError("no CARMEN logs in DSLOC_DATASETS_DIR");
  return false;
}

// Registration of one scan after `range(0)` previous scans were added (reference poses): the
// per-scan cost should stay flat as the number of previous scans grows. range(1): 1 branch and
// bound (shipped), 0 the exhaustive search (the baseline, same result).
void BM_RegisterAfterPreviousScans(benchmark::State& state) {
  if (!HaveLogs(state)) return;
  const CarmenLog& log = IntelLog();
  const auto previous = static_cast<std::size_t>(state.range(0));
  RegistrationParams rp;
  rp.branch_and_bound = state.range(1) == 1;
  ScanRegistrar reg{rp};
  for (std::size_t i = 0; i < previous; ++i) reg.Add(log.scans[i].laser_pose, log.scans[i].scan);
  const CarmenScan& s = log.scans[previous];
  for (auto _ : state) {
    benchmark::DoNotOptimize(reg.Register(s.laser_pose, s.scan));
  }
  state.counters["reference_cells"] = static_cast<double>(reg.reference_cells());
}
BENCHMARK(BM_RegisterAfterPreviousScans)
    ->ArgsProduct({{10, 100, 300, 600, 900}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

// The whole Intel log: raw odometry + registration + modified HIMM + feature map.
void BM_BuildIntelMap(benchmark::State& state) {
  if (!HaveLogs(state)) return;
  std::vector<MapInput> in;
  for (const CarmenScan& s : IntelLog().scans) in.push_back({s.odometry, s.scan});
  MapBuilderParams p;
  p.initial_pose = IntelLog().scans.front().laser_pose;
  for (auto _ : state) benchmark::DoNotOptimize(BuildMap(in, p).registered);
  state.counters["scans"] = static_cast<double>(in.size());
}
BENCHMARK(BM_BuildIntelMap)->Unit(benchmark::kSecond)->Iterations(1);

// The whole Freiburg 079 log (4791 scans): range(0) 1 with the loop closures' pose graph
// (shipped), 0 the front end alone.
void BM_BuildFreiburg079Map(benchmark::State& state) {
  if (!HaveLogs(state)) return;
  std::vector<MapInput> in;
  for (const CarmenScan& s : Freiburg079Log().scans) in.push_back({s.odometry, s.scan});
  MapBuilderParams p;
  p.initial_pose = Freiburg079Log().scans.front().laser_pose;
  p.loops.enabled = state.range(0) == 1;
  int closures = 0;
  for (auto _ : state) closures = BuildMap(in, p).loop_closures;
  state.counters["scans"] = static_cast<double>(in.size());
  state.counters["loop_closures"] = closures;
}
BENCHMARK(BM_BuildFreiburg079Map)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace dsloc

BENCHMARK_MAIN();
