// Forked seed runs: the same verdicts and figures as one in-process run per seed, in seed order
// whatever the number of workers; totals over the seeds. Source: scenarios/seed_runs.h.
#include "scenarios/seed_runs.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/checked_run.h"
#include "sim/trace.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

RunScenario Scenario(const std::string& name, const std::string& tail) {
  return LoadRunScenario(testing_files::OfficeScenario(name, 2, tail));
}

TEST(SeedRuns, ForkedWorkersGiveTheInProcessResultsInSeedOrder) {
  const std::vector<RunScenario> scenarios = {
      Scenario("sr_ok.yaml", ""),
      Scenario("sr_bad.yaml", "expect:\n  markings: [{places: [P13]}]\n")};
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  SeedRunOptions one;
  int calls = 0;
  one.progress = [&calls](int done, int total, const RunScenario&, const SeedRun&) {
    ++calls;
    EXPECT_EQ(total, 6);
    EXPECT_EQ(done, calls);
  };
  const auto a = RunSeeds(scenarios, seeds, one);
  EXPECT_EQ(calls, 6);
  SeedRunOptions two;
  two.jobs = 2;
  const auto b = RunSeeds(scenarios, seeds, two);
  ASSERT_EQ(a.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(a[i].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      RunOptions o;
      o.seed = seeds[k];
      const RunResult direct = RunAndCheck(scenarios[i], o);
      for (const auto& runs : {a[i], b[i]}) {
        const SeedRun& r = runs[k];
        EXPECT_EQ(r.seed, seeds[k]);
        EXPECT_EQ(r.pass, AllPassed(direct.checks));
        EXPECT_EQ(r.trace_hash, HexDigest(direct.trace_hash));
        EXPECT_EQ(r.published.published_scans, direct.published.published_scans);
        EXPECT_EQ(r.published.worst_error_m, direct.published.worst_error_m);
        EXPECT_EQ(r.first_p16_s, direct.first_p16);
      }
    }
  }
  EXPECT_TRUE(a[0][0].pass);
  EXPECT_TRUE(a[0][0].failed.empty());
  ASSERT_EQ(a[1][2].failed.size(), 1u);
  EXPECT_EQ(a[1][2].failed[0].name, "marking sequence");
  EXPECT_THAT(a[1][2].failed[0].detail, HasSubstr("expected [P13]"));
  EXPECT_EQ(TotalOverSeeds(a[0]).passed, 3);
  EXPECT_EQ(TotalOverSeeds(a[1]).passed, 0);
}

TEST(SeedRuns, TotalsOverTheSeeds) {
  auto run = [](bool pass, int scans, int wrong, std::optional<double> worst,
                std::optional<double> first_correct) {
    SeedRun r;
    r.pass = pass;
    r.published.published_scans = scans;
    r.published.wrong_published_scans = wrong;
    r.published.worst_error_m = worst;
    r.published.worst_angle_deg = worst ? std::optional<double>(2.0) : std::nullopt;
    r.published.first_correct_s = first_correct;
    r.published.p16_left_count = 1;
    return r;
  };
  const SeedRunTotals t =
      TotalOverSeeds({run(true, 10, 0, 0.1, 3.0), run(false, 20, 5, 6.0, 9.0),
                      run(false, 0, 0, std::nullopt, std::nullopt), run(true, 5, 0, 0.2, 4.0)});
  EXPECT_EQ(t.seeds, 4);
  EXPECT_EQ(t.passed, 2);
  EXPECT_EQ(t.published_scans, 35);
  EXPECT_EQ(t.wrong_published_scans, 5);
  EXPECT_EQ(t.seeds_with_wrong, 1);
  EXPECT_EQ(t.worst_error_m, 6.0);
  EXPECT_EQ(t.worst_angle_deg, 2.0);
  EXPECT_EQ(t.median_first_correct_s, 4.0);  // of 3, 4 and 9 s
  EXPECT_EQ(t.never_correct, 1);
  EXPECT_EQ(t.p16_left_count, 4);
  const SeedRunTotals none = TotalOverSeeds({});
  EXPECT_FALSE(none.worst_error_m.has_value());
  EXPECT_FALSE(none.median_first_correct_s.has_value());
}

TEST(SeedRuns, AChildsInputErrorReachesTheParent) {
  // A goal inside a wall is found when the run starts, i.e. in the child.
  const RunScenario s = Scenario("sr_goal.yaml", "behaviour: {goals: [[12.0, 2.5]]}\n");
  try {
    RunSeeds({s}, {1, 2}, SeedRunOptions{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("behaviour.goals[0]: (12.00, 2.50) is outside the map"));
  }
}

TEST(SeedRuns, KeepErrorsRecordsTheChildsErrorAndEveryCheck) {
  const RunScenario bad = Scenario("sr_goal_kept.yaml", "behaviour: {goals: [[12.0, 2.5]]}\n");
  const RunScenario ok = Scenario("sr_ok_kept.yaml", "");
  SeedRunOptions o;
  o.keep_errors = true;
  const auto r = RunSeeds({bad, ok}, {1, 2}, o);
  for (const SeedRun& run : r[0]) {
    EXPECT_FALSE(run.pass);
    ASSERT_TRUE(run.error.has_value());
    EXPECT_THAT(*run.error, HasSubstr("is outside the map"));
  }
  for (const SeedRun& run : r[1]) {
    EXPECT_TRUE(run.pass);
    EXPECT_FALSE(run.error.has_value());
    EXPECT_FALSE(run.checks.empty());
    EXPECT_GE(run.wall_seconds, 0.0);
  }
}

}  // namespace
}  // namespace dsloc
