// The sweep library: spec expansion order, shards, the spec hash, overrides, and jobs that give
// the same result serially and on two threads at once. Source: scenarios/sweeps/README.md.
#include "scenarios/sweep/sweep_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <thread>

#include "core/localizer/localizer_key_text.h"
#include "scenarios/sweep/sweep_job.h"
#include "scenarios/sweep/sweep_overrides.h"
#include "tests/core/localizer/key_test_values.h"
#include "tests/support/sweep_fixture.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_sweep::TestDir;
using testing_sweep::TinySpec;
using testing_sweep::Write;

TEST(SweepSpec, ExpandsScenarioMajorThenGridThenSeeds) {
  const std::string dir = TestDir();
  const SweepSpec spec = LoadSweepSpec(TinySpec(dir, "spec.yaml", 3));
  ASSERT_EQ(spec.points.size(), 4u);
  EXPECT_EQ(spec.parameters,
            (std::vector<std::string>{"crowd.size", "thresholds.corruption_percent"}));
  const auto jobs = PlanSweep(spec);
  ASSERT_EQ(jobs.size(), 12u);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].id, static_cast<int>(i));
  EXPECT_EQ(jobs[0].seed, 1u);
  EXPECT_EQ(jobs[2].seed, 3u);
  EXPECT_EQ(FormatPoint(jobs[3].point), "crowd.size=2 thresholds.corruption_percent=30");
  EXPECT_EQ(PointJson(jobs[11].point), "{\"crowd.size\":2,\"thresholds.corruption_percent\":50}");
  // Shards partition the jobs.
  std::multiset<int> ids;
  for (int k = 0; k < 5; ++k) {
    for (const auto& j : ShardJobs(jobs, k, 5)) ids.insert(j.id);
  }
  EXPECT_EQ(ids.size(), jobs.size());
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), jobs.size());
}

// A point's JSON text is its identity in the spec hash and the store: values as %.15g prints them.
TEST(SweepSpec, PointJsonPrintsValuesAsFifteenDigits) {
  const SweepPoint p = {
      {"a", 0.1},  {"b", 2.5},      {"c", 1e-05}, {"d", 30.0}, {"e", 0.30000000000000004},
      {"f", -7.0}, {"g", 1.0 / 3.0}};
  std::string expected = "{";
  for (const auto& [k, v] : p) {
    expected += (expected.size() > 1 ? ",\"" : "\"") + k + "\":" + FormatValue(v);
  }
  expected += "}";
  EXPECT_EQ(PointJson(p), expected);
  EXPECT_EQ(PointJson(p),
            "{\"a\":0.1,\"b\":2.5,\"c\":1e-05,\"d\":30,\"e\":0.3,\"f\":-7,"
            "\"g\":0.333333333333333}");
  EXPECT_EQ(PointJson({}), "{}");
}

TEST(SweepSpec, HashFollowsTheScenarioTextAndTheSeeds) {
  const std::string dir = TestDir();
  const std::string path = TinySpec(dir);
  const std::uint64_t h = LoadSweepSpec(path).hash;
  EXPECT_EQ(LoadSweepSpec(path).hash, h);
  EXPECT_NE(LoadSweepSpec(TinySpec(dir, "three.yaml", 3)).hash, h);
  std::ofstream(dir + "tiny.yaml", std::ios::app) << "# edited\n";
  EXPECT_NE(LoadSweepSpec(path).hash, h);
}

TEST(SweepSpec, ListAndRangeAxes) {
  const std::string dir = TestDir();
  TinySpec(dir);
  const SweepSpec s = LoadSweepSpec(
      Write(dir + "l.yaml",
            "scenarios: [tiny.yaml]\n"
            "grid: {thresholds.variance_m2: {from: 10, to: 30, step: 10}}\n"
            "list: [{laser.noise_sd: 0.02}, {odometry.slip_k: 0.01, samples.local: 50}]\n"
            "seeds: [4]\n"));
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(FormatPoint(s.points[0]), "laser.noise_sd=0.02 thresholds.variance_m2=10");
  EXPECT_EQ(FormatPoint(s.points[5]),
            "odometry.slip_k=0.01 samples.local=50 thresholds.variance_m2=30");
  const std::string both =
      Write(dir + "b.yaml",
            "scenarios: [tiny.yaml]\ngrid: {samples.local: [50]}\nlist: [{samples.local: 60}]\n"
            "seeds: [1]\n");
  try {
    LoadSweepSpec(both);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("samples.local is in both grid and list"));
  }
}

TEST(SweepOverrides, SetTheScenarioFields) {
  const std::string dir = TestDir();
  const RunScenario base = LoadRunScenario(testing_sweep::TinyScenario(dir));
  auto with = [&](const std::string& name, double v) {
    OverrideResult r = ApplyOverride(base, name, v);
    EXPECT_EQ(r.error, "") << name;
    return r.scenario;
  };
  EXPECT_EQ(with("thresholds.corruption_percent", 35).localizer.thresholds.corruption_percent, 35);
  EXPECT_EQ(with("thresholds.variance_m2", 12).localizer.thresholds.variance_m2, 12);
  EXPECT_EQ(with("samples.global", 321).localizer.counts.global_samples, 321);
  EXPECT_EQ(with("laser.noise_sd", 0.04).sim.config.robot.lasers.front().noise_sd, 0.04);
  EXPECT_EQ(with("odometry.wheel_base_scale", 1.02).sim.config.robot.odometry.wheel_base_scale,
            1.02);
  EXPECT_EQ(with("crowd.size", 1).sim.config.crowd.walkers.size(), 1u);
  EXPECT_THAT(ApplyOverride(base, "crowd.size", 3).error, HasSubstr("only 2 pedestrians"));
  EXPECT_THAT(ApplyOverride(base, "samples.local", 5).error, HasSubstr("[10, 100000]"));
  EXPECT_THAT(ApplyOverride(base, "thresholds.range_error_fraction", 0).error, HasSubstr("(0, 1]"));
}

TEST(SweepOverrides, EveryLocalizationKeyOfTheTableIsOneWithItsRange) {
  const std::string dir = TestDir();
  const RunScenario base = LoadRunScenario(testing_sweep::TinyScenario(dir));
  const auto& names = SweepOverrideNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const LocalizerKey& k : LocalizerKeys()) {
    const std::string name(k.name);
    EXPECT_TRUE(IsSweepOverride(name)) << name;
    EXPECT_EQ(std::count(names.begin(), names.end(), name), 1) << name;
    const double v = testing_keys::OtherValue(k);
    const OverrideResult r = ApplyOverride(base, name, v);
    EXPECT_EQ(r.error, "") << name;
    EXPECT_DOUBLE_EQ(k.get(r.scenario.localizer), v) << name;
    EXPECT_EQ(CheckOverrideValue(name, std::nan("")), "a finite number") << name;
    if (k.type == KeyType::kNumber || k.type == KeyType::kInteger) {
      const double low = k.range.lo_open ? k.range.lo : k.range.lo - 1;
      EXPECT_EQ(CheckOverrideValue(name, low), DescribeKeyRange(k)) << name;
      EXPECT_EQ(ApplyOverride(base, name, low).error, "expected " + DescribeKeyRange(k)) << name;
    }
  }
  EXPECT_EQ(CheckOverrideValue("status_switching", 0.5), "0 or 1 (false or true)");
  EXPECT_EQ(ApplyOverride(base, "ray_caster", 0).scenario.localizer.ray_caster, "exact");
  // The spread's memory bound holds for a sweep as for a scenario.
  const OverrideResult big = ApplyOverride(ApplyOverride(base, "samples.global", 100000).scenario,
                                           "spread_candidates", 21);
  EXPECT_EQ(big.error, "expected at most 2000000 poses per spread with samples.global = 100000");
  // The non-localization overrides keep their own rules.
  EXPECT_EQ(CheckOverrideValue("laser.noise_sd", -1), "a number >= 0");
  EXPECT_EQ(CheckOverrideValue("odometry.slip_k", 0.01), "");
  EXPECT_EQ(CheckOverrideValue("crowd.size", 1.5), "an integer in [0, 10000]");
  EXPECT_EQ(CheckOverrideValue("odometry.wheel_base_scale", 3), "a scale factor in [0.5, 2]");
  EXPECT_EQ(CheckOverrideValue("thresholds.bogus", 1), "a known parameter");
}

TEST(SweepJob, SameResultSeriallyAndOnTwoThreadsAtOnce) {
  const std::string dir = TestDir();
  const SweepSpec spec = LoadSweepSpec(TinySpec(dir));
  const RunScenario base = LoadRunScenario(spec.scenario_paths[0]);
  const auto jobs = PlanSweep(spec);
  const SweepJobResult a = RunSweepJob(base, jobs[2]), b = RunSweepJob(base, jobs[3]);
  EXPECT_NE(a.trace_hash, b.trace_hash);  // another seed
  SweepJobResult ta, tb;
  std::thread t1([&] { ta = RunSweepJob(base, jobs[2]); });
  std::thread t2([&] { tb = RunSweepJob(base, jobs[3]); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta.trace_hash, a.trace_hash);
  EXPECT_EQ(tb.trace_hash, b.trace_hash);
  EXPECT_EQ(ta.metrics, a.metrics);
  // The corruption threshold does not reach the trace below the corruption ratio (~21 % here)...
  EXPECT_EQ(RunSweepJob(base, jobs[6]).trace_hash, a.trace_hash);
  // ...but a crowd of 0 changes the world.
  EXPECT_NE(RunSweepJob(base, jobs[0]).trace_hash, a.trace_hash);
}

}  // namespace
}  // namespace dsloc
