// Benchmark: one full filter update (1000 samples x 181 beams) per similarity and ray caster, and
// the shipped update's cost against the sample count and the beam count (scaling plots).
// Source: ParticleFilter::Update as the localizer runs it; ratio to RM baseline (PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/filter/particle_filter.h"
#include "core/filter/sample_init.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/raycast/ray_cast_exact.h"
#include "core/raycast/ray_caster.h"
#include "scenarios/synthetic/synthetic_hall.h"
#include "scenarios/synthetic/synthetic_scan.h"
#include "tools/bench/core_bench_support.h"

namespace dsloc {
namespace {

const OccupancyGrid& Hall() {
  static const OccupancyGrid g = SyntheticHall(0.05);
  return g;
}
const FeatureMap& Features() {
  static const FeatureMap f = ExtractFeatureMap(Hall());
  return f;
}

// Times f.Update(obs) with the set restored to `start` (untimed) before each iteration.
void TimeUpdates(benchmark::State& state, ParticleFilter& f, const SampleSet& start,
                 const Observation& obs, const Similarity& sim, Rng& rng) {
  for (auto _ : state) {
    state.PauseTiming();
    f.SetSamples(start);
    state.ResumeTiming();
    const UpdateResult r = f.Update(obs, sim, rng);
    benchmark::DoNotOptimize(r);
  }
}

// One ParticleFilter::Update as the localizer runs it (similarity over all samples, eq. (1) with
// the prior weights, best sample, ESS test); the set is restored each iteration so every
// iteration weighs the same 1000 samples without resampling.
void BM_Update(benchmark::State& state, std::string similarity, std::string caster_name) {
  const auto caster = MakeRayCaster(caster_name, Hall());
  const MapContext ctx{Hall(), *caster, &Features()};
  const auto sim = MakeSimilarity(similarity, ctx);
  Rng rng(1), noise(2);
  LocalizerParams params;
  params.resample_ess_fraction = 0.0;  // time the weighting, not a resampling
  params.counts.local_samples = 1000;
  ParticleFilter f(FilterParamsOf(params));
  const SampleSet start = InitUniformFree(Hall(), 1000, rng);
  const Observation obs = MakeObservation(SimulateScan(Hall(), {5.0, 12.5, 0.3}, 0.01, noise));
  TimeUpdates(state, f, start, obs, *sim, rng);
  state.SetItemsProcessed(state.iterations() * 1000 * 181);
}

// A scan of `beams` beams over 180 deg seen exactly from `pose` (plus 1 cm noise).
LaserScan ScanOfBeams(const Pose2& pose, int beams, Rng& noise) {
  LaserScan s = PaperScanGeometry();
  s.angle_increment = std::numbers::pi / (beams - 1);
  s.ranges.assign(static_cast<std::size_t>(beams), kNoReturn);
  s.ranges = ExactRayCaster(Hall()).Scan(pose, FanOf(s));
  for (double& r : s.ranges) {
    if (std::isfinite(r)) r = std::max(s.range_min, r + 0.01 * noise.Normal());
  }
  return s;
}

// The shipped update (RISF on the marching caster, every beam of the scan, the ESS rule,
// resampling and roughening at their defaults) of range(0) samples spread uniformly over the
// free cells, on a scan of range(1) beams. The set is restored before each iteration.
void BM_UpdateScaling(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0)), beams = static_cast<int>(state.range(1));
  const auto caster = MakeRayCaster("marching", Hall());
  const MapContext ctx{Hall(), *caster, &Features()};
  const auto sim = MakeSimilarity("risf", ctx);
  Rng rng(1), noise(2);
  LocalizerParams params;
  params.counts.local_samples = samples;
  ParticleFilter f(FilterParamsOf(params));
  const SampleSet start = InitUniformFree(Hall(), samples, rng);
  const Observation obs = MakeObservation(ScanOfBeams({5.0, 12.5, 0.3}, beams, noise));
  TimeUpdates(state, f, start, obs, *sim, rng);
  state.SetItemsProcessed(state.iterations() * samples * beams);
  state.counters["samples"] = samples;
  state.counters["beams"] = beams;
}

}  // namespace
}  // namespace dsloc

int main(int argc, char** argv) {
  // Cost against the sample count at the localizer's 61 beams, then against the beam count at
  // 1000 samples.
  for (const int n : {100, 300, 1000, 3000, 10000, 30000, 100000}) {
    benchmark::RegisterBenchmark("BM_UpdateScaling", dsloc::BM_UpdateScaling)
        ->Args({n, 61})
        ->Unit(benchmark::kMillisecond);
  }
  for (const int b : {16, 31, 61, 121, 181, 361, 721}) {
    benchmark::RegisterBenchmark("BM_UpdateScaling", dsloc::BM_UpdateScaling)
        ->Args({1000, b})
        ->Unit(benchmark::kMillisecond);
  }
  const std::pair<const char*, const char*> runs[] = {{"risf", "range_image"},
                                                      {"risf", "strip_table"},
                                                      {"risf", "marching"},
                                                      {"risf+asf", "range_image"},
                                                      {"risf+asf", "strip_table"},
                                                      {"risf+asf", "marching"},
                                                      {"risf", "exact"}};
  for (const auto& [sim, caster] : runs) {
    benchmark::RegisterBenchmark((std::string("BM_Update/") + sim + "/" + caster).c_str(),
                                 dsloc::BM_Update, sim, caster)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
  }
  benchmark::Initialize(&argc, argv);
  dsloc::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios(
      {{"BM_Update/risf/range_image/min_time:1.000", "BM_Update/risf/marching/min_time:1.000"},
       {"BM_Update/risf+asf/range_image/min_time:1.000",
        "BM_Update/risf+asf/marching/min_time:1.000"},
       {"BM_Update/risf/strip_table/min_time:1.000", "BM_Update/risf/marching/min_time:1.000"},
       {"BM_Update/risf+asf/strip_table/min_time:1.000",
        "BM_Update/risf+asf/marching/min_time:1.000"}});
  benchmark::Shutdown();
  return 0;
}
