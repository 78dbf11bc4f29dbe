// Benchmark: reference-range ray casting per method on the hall workload, and its cost against
// the map's size (square maps of tiled halls, 10 m to 200 m).
// Source: 10 m x 35 m hall at 0.05 m, 1000 poses, 181 beams over 180 deg, 25 m (PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "core/raycast/ray_cast_exact.h"
#include "core/raycast/ray_cast_range_image.h"
#include "core/raycast/ray_caster.h"
#include "scenarios/synthetic/range_error.h"
#include "scenarios/synthetic/synthetic_hall.h"
#include "tools/bench/core_bench_support.h"

namespace dsloc {
namespace {

const OccupancyGrid& Hall() {
  static const OccupancyGrid g = SyntheticHall(0.05);
  return g;
}
const std::vector<Pose2>& Poses() {
  static const std::vector<Pose2> p = RandomFreePoses(Hall(), 1000, 1);
  return p;
}

void BM_Build(benchmark::State& state, std::string method) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto c = MakeRayCaster(method, Hall());
    bytes = c->MemoryBytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["table_MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_Cast(benchmark::State& state, std::string method) {
  const auto caster = MakeRayCaster(method, Hall());
  const BeamFan fan = PaperFan();
  double sum = 0.0, ms = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<double> r = caster->ScanBatch(Poses(), fan);
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    sum += r[r.size() / 2];
    benchmark::DoNotOptimize(sum);
  }
  const double rays = static_cast<double>(Poses().size()) * fan.count;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rays));
  // A plain number (ms of wall time per 1000 x 181 batch), not a rate with an "s" suffix.
  state.counters["ms_per_update"] = benchmark::Counter(ms, benchmark::Counter::kAvgIterations);
  state.counters["table_MB"] = static_cast<double>(caster->MemoryBytes()) / 1e6;
  if (method != "exact") {
    const RangeErrorStats s = CompareCasters(*caster, ExactRayCaster(Hall()), Poses(), fan);
    state.counters["err_mean_m"] = s.mean;
    state.counters["err_p99_m"] = s.p99;
    state.counters["err_max_m"] = s.max;
  }
}

// The range image's batch with its AVX2 kernel (range(0) = 1) or scalar throughout (0): the same
// ranges, so only the time differs.
void BM_CastRangeImageKernel(benchmark::State& state) {
  RangeImageParams params;
  params.vector_kernel = state.range(0) != 0;
  const RangeImageRayCaster caster(Hall(), params);
  const BeamFan fan = PaperFan();
  double sum = 0.0;
  for (auto _ : state) {
    const std::vector<double> r = caster.ScanBatch(Poses(), fan);
    sum += r[r.size() / 2];
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * Poses().size()) *
                          fan.count);
}

// Table build and one 1000 x 181 batch on a square map of range(0) m of tiled halls.
void BM_CastMapSize(benchmark::State& state, std::string method) {
  const double side = static_cast<double>(state.range(0));
  const OccupancyGrid map = TiledHalls(side);
  const std::vector<Pose2> poses = RandomFreePoses(map, 1000, 1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto caster = MakeRayCaster(method, map);
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const BeamFan fan = PaperFan();
  double sum = 0.0;
  for (auto _ : state) {
    const std::vector<double> r = caster->ScanBatch(poses, fan);
    sum += r[r.size() / 2];
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * poses.size()) * fan.count);
  state.counters["side_m"] = side;
  state.counters["build_ms"] = build_ms;
  state.counters["table_MB"] = static_cast<double>(caster->MemoryBytes()) / 1e6;
}

}  // namespace
}  // namespace dsloc

int main(int argc, char** argv) {
  for (const char* m : {"marching", "exact"}) {
    for (const int side : {10, 25, 50, 100, 200}) {
      benchmark::RegisterBenchmark((std::string("BM_CastMapSize/") + m).c_str(),
                                   dsloc::BM_CastMapSize, m)
          ->Arg(side)
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (const char* m : {"exact", "marching", "strip_table", "range_image"}) {
    benchmark::RegisterBenchmark((std::string("BM_Build/") + m).c_str(), dsloc::BM_Build, m)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(m == std::string("strip_table") || m == std::string("range_image") ? 2 : 20);
    benchmark::RegisterBenchmark((std::string("BM_Cast/") + m).c_str(), dsloc::BM_Cast, m)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  for (const int vector : {0, 1}) {
    benchmark::RegisterBenchmark("BM_CastRangeImageKernel", dsloc::BM_CastRangeImageKernel)
        ->Arg(vector)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  benchmark::Initialize(&argc, argv);
  dsloc::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios(
      {{"BM_CastRangeImageKernel/1/min_time:1.000", "BM_CastRangeImageKernel/0/min_time:1.000"},
       {"BM_Cast/range_image/min_time:1.000", "BM_Cast/marching/min_time:1.000"},
       {"BM_Cast/strip_table/min_time:1.000", "BM_Cast/marching/min_time:1.000"},
       {"BM_Cast/exact/min_time:1.000", "BM_Cast/marching/min_time:1.000"}});
  benchmark::Shutdown();
  return 0;
}
