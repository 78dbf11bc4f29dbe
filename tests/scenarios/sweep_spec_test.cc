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
  EXPECT_EQ(FormatPoint(spec.points[static_cast<std::size_t>(jobs[3].point)]),
            "crowd.size=2 thresholds.corruption_percent=30");
  EXPECT_EQ(PointJson(spec.points[static_cast<std::size_t>(jobs[11].point)]),
            "{\"crowd.size\":2,\"thresholds.corruption_percent\":50}");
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
  // File parameters are checked by the loader, on each scenario.
  EXPECT_EQ(CheckOverrideValue("laser.noise_sd", -1), "");
  EXPECT_EQ(CheckOverrideValue("laser.noise_sd", std::nan("")), "a finite number");
  EXPECT_EQ(CheckOverrideValue("crowd.size", 1.5), "an integer in [0, 10000]");
  EXPECT_EQ(CheckOverrideValue("thresholds.bogus", 1), "a known parameter");
}

// Keys of the scenario and robot files go through the loader: its fields, rules and messages.
TEST(SweepOverrides, FileParametersAreReadByTheScenarioLoader) {
  const std::string dir = TestDir();
  const RunScenario base = LoadRunScenario(testing_sweep::TinyScenario(dir));
  auto with = [&](const SweepPoint& p) {
    OverrideResult r = ApplyPoint(base, p);
    EXPECT_EQ(r.error, "") << FormatPoint(p);
    return r.scenario;
  };
  const RunScenario a = with({{"crowd.speed", 1.1},
                              {"duration", 2.5},
                              {"laser.dropout", 0.1},
                              {"lost_after_updates", 7},
                              {"odometry.slip_k", 0.02},
                              {"robot.max_linear", 0.7}});
  EXPECT_EQ(a.sim.duration, 2.5);
  EXPECT_EQ(a.sim.config.robot.lasers.front().dropout, 0.1);
  EXPECT_EQ(a.sim.config.robot.odometry.slip_k, 0.02);
  EXPECT_EQ(a.sim.config.robot.limits.max_linear, 0.7);
  ASSERT_EQ(a.sim.config.crowd.walkers.size(), 2u);
  for (const auto& w : a.sim.config.crowd.walkers) EXPECT_EQ(w.speed, 1.1);
  EXPECT_EQ(a.localizer.lost.lost_after_updates, 7);
  // Everything else stays as the files say.
  EXPECT_EQ(a.sim.config.robot.lasers.front().noise_sd,
            base.sim.config.robot.lasers.front().noise_sd);
  EXPECT_EQ(a.localizer.counts.global_samples, 200);
  EXPECT_EQ(with({{"laser.noise_sd", 0.04}}).sim.config.robot.lasers.front().noise_sd, 0.04);
  // The loader's rules and messages, naming the file, line and key.
  const std::string duration = ApplyPoint(base, {{"duration", -1}}).error;
  EXPECT_THAT(duration, HasSubstr("tiny.yaml:4:"));
  EXPECT_THAT(duration, HasSubstr("duration: expected a finite number > 0, got '-1'"));
  const std::string slip = ApplyPoint(base, {{"odometry.slip_k", 2}}).error;
  EXPECT_THAT(slip, HasSubstr("jinny.yaml"));
  EXPECT_THAT(slip, HasSubstr("odometry.slip_k: expected a number in [0, 1], got '2'"));
  EXPECT_THAT(ApplyPoint(base, {{"laser.noise_sd", -0.5}}).error,
              HasSubstr("noise_sd: expected a finite number >= 0"));
  EXPECT_THAT(ApplyPoint(base, {{"crowd.speed", 9}}).error,
              HasSubstr("speed: expected a number in [0.1, 3]"));
  EXPECT_THAT(ApplyPoint(base, {{"odometry.placement_radius_scale", 1.1}}).error,
              HasSubstr("applies to omni-drive robots only"));
  // The file was read again, not edited.
  EXPECT_EQ(LoadRunScenario(base.sim.file).sim.duration, 3.0);
}

TEST(SweepSpec, RejectsEmptyGridsRepeatedJobsAndScenariosWithoutExpectations) {
  const std::string dir = TestDir();
  TinySpec(dir);
  Write(dir + "sim_only.yaml",
        std::string("world: ") + DSLOC_SOURCE_DIR + "/sim/worlds/exhibition_hall.yaml\n" +
            "robot: " + DSLOC_SOURCE_DIR + "/robots/jinny.yaml\nstart: [5.0, 18.0, 90]\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"scenarios: [tiny.yaml]\ngrid: {}\nseeds: [1]\n", "grid: expected at least one"},
      {"scenarios: [tiny.yaml, tiny.yaml]\nseeds: [1]\n", "tiny.yaml is listed twice"},
      {"scenarios: [tiny.yaml]\nlist: [{duration: 2}, {duration: 2}]\nseeds: [1]\n",
       "the point duration=2 comes twice"},
      {"scenarios: [sim_only.yaml]\nseeds: [1]\n", "has no expect: block"},
      {"scenarios: [tiny.yaml]\ngrid: {duration: [1, 2]}\nseeds: {from: 1, count: 100000}\n"
       "list: [{samples.local: 10}, {samples.local: 11}, {samples.local: 12},"
       " {samples.local: 13}, {samples.local: 14}, {samples.local: 15}]\n",
       "1200000 jobs (scenarios x points x seeds), more than the cap of 1000000"},
      {"scenarios: [tiny.yaml]\ngrid:\n  samples.local: {from: 10, to: 60009, step: 1}\n"
       "  samples.global: [10, 20]\nseeds: [1]\n",
       "more than the cap of 100000"},
      {"scenarios: [tiny.yaml]\ngrid: {odometry.slip_k: [0.1, 5]}\nseeds: [1]\n",
       "odometry.slip_k=5 on tiny.yaml: "},
  };
  for (const auto& [body, expected] : cases) {
    try {
      LoadSweepSpec(Write(dir + "bad.yaml", body));
      ADD_FAILURE() << "no error for " << body;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(expected)) << body;
    }
  }
}

TEST(SweepJob, SameResultSeriallyAndOnTwoThreadsAtOnce) {
  const std::string dir = TestDir();
  const SweepSpec spec = LoadSweepSpec(TinySpec(dir));
  const RunScenario base = LoadRunScenario(spec.scenario_paths[0]);
  const auto jobs = PlanSweep(spec);
  auto run = [&spec, &base](const SweepJob& j) {
    return RunSweepJob(base, spec.points[static_cast<std::size_t>(j.point)], j.seed);
  };
  const SweepJobResult a = run(jobs[2]), b = run(jobs[3]);
  EXPECT_NE(a.trace_hash, b.trace_hash);  // another seed
  SweepJobResult ta, tb;
  std::thread t1([&] { ta = run(jobs[2]); });
  std::thread t2([&] { tb = run(jobs[3]); });
  t1.join();
  t2.join();
  EXPECT_EQ(ta.trace_hash, a.trace_hash);
  EXPECT_EQ(tb.trace_hash, b.trace_hash);
  EXPECT_EQ(ta.metrics, a.metrics);
  // The corruption threshold does not reach the trace below the corruption ratio (~21 % here)...
  EXPECT_EQ(run(jobs[6]).trace_hash, a.trace_hash);
  // ...but a crowd of 0 changes the world.
  EXPECT_NE(run(jobs[0]).trace_hash, a.trace_hash);
}

}  // namespace
}  // namespace dsloc
