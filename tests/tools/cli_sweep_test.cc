// `dsloc sweep` in a child process: plan, spec validation, workers and shards, resume, refine.
// Source: dsloc sweep schema (scenarios/sweeps/README.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/support/sweep_fixture.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_cli::RunCli;
using testing_sweep::TestDir;
using testing_sweep::TinySpec;
using testing_sweep::Write;

std::string Rows(const std::string& store) {
  const auto r = RunCli("sweep rows " + store);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(CliSweep, PlanListsJobsInADeterministicOrder) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const auto a = RunCli("sweep plan " + spec);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr("8 jobs"));
  EXPECT_THAT(a.out,
              HasSubstr("0\ttiny.yaml\tseed 1\tcrowd.size=0 thresholds.corruption_percent=30"));
  EXPECT_THAT(a.out,
              HasSubstr("7\ttiny.yaml\tseed 2\tcrowd.size=2 thresholds.corruption_percent=50"));
  EXPECT_EQ(a.out, RunCli("sweep plan " + spec).out);
  const auto j = RunCli("sweep plan " + spec + " --json --shard 1/3");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_THAT(j.out,
              HasSubstr("{\"id\":1,\"scenario\":\"tiny.yaml\",\"overrides\":"
                        "{\"crowd.size\":0,\"thresholds.corruption_percent\":30},\"seed\":2}"));
  EXPECT_THAT(j.out, HasSubstr("{\"id\":4,"));
  EXPECT_THAT(j.out, Not(HasSubstr("{\"id\":2,")));
}

TEST(CliSweep, BadSpecsExitTwoWithFileLineAndKey) {
  const std::string dir = TestDir();
  TinySpec(dir);
  struct Case {
    std::string body, expected;
  };
  const Case cases[] = {
      {"scenarios: [tiny.yaml]\nseeds: [1]\nseedz: 3\n", "seedz"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.corruption_percent: [30, 150]\nseeds: [1]\n",
       "spec_bad.yaml:3:"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.corruption_percent: [30, 150]\nseeds: [1]\n",
       "expected a number in [0, 100]"},
      {"scenarios: [tiny.yaml]\ngrid:\n  thresholds.bogus: [1]\nseeds: [1]\n",
       "grid.thresholds.bogus: unknown parameter"},
      {"scenarios: [tiny.yaml]\nlist:\n  - {samples.global: 12.5}\nseeds: [1]\n",
       "an integer in [10, 100000]"},
      {"scenarios: [tiny.yaml]\ngrid: {crowd.size: [5]}\nseeds: [1]\n",
       "the scenario has only 2 pedestrians"},
      {"scenarios: [tiny.yaml]\nseeds: [1, 1]\n", "listed twice"},
      {"scenarios: [tiny.yaml]\nseeds: [1]\nmetrics: [speed]\n", "unknown metric 'speed'"},
      {"scenarios: [missing.yaml]\nseeds: [1]\n", "missing.yaml: cannot open"},
  };
  for (const auto& c : cases) {
    const std::string spec = Write(dir + "spec_bad.yaml", c.body);
    const auto r = RunCli("sweep plan " + spec);
    EXPECT_EQ(r.exit_code, 2) << c.body;
    EXPECT_THAT(r.err, HasSubstr(c.expected)) << c.body;
  }
  EXPECT_EQ(
      RunCli("sweep run " + dir + "spec.yaml --out " + dir + "x.sqlite --shard 3/3").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "x.sqlite"));
}

TEST(CliSweep, RowsAreTheSameWhateverWorkersAndShards) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const auto one = RunCli("sweep run " + spec + " --out " + dir + "one.sqlite --jobs 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.err, HasSubstr("sweep: 8/8 jobs"));
  EXPECT_THAT(one.err, HasSubstr("ETA"));
  const std::string rows = Rows(dir + "one.sqlite");
  EXPECT_EQ(Lines(rows), 9) << rows;  // header + 8 jobs
  // Without walkers there is nothing to corrupt the scan; with two there is.
  EXPECT_THAT(rows, HasSubstr("\"crowd.size\":0"));
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + dir + "two.sqlite --jobs 2 -q").exit_code, 0);
  EXPECT_EQ(Rows(dir + "two.sqlite"), rows);
  for (int i = 0; i < 3; ++i) {
    const auto r = RunCli("sweep run " + spec + " --out " + dir + "s" + std::to_string(i) +
                          ".sqlite -q --shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto m = RunCli("sweep merge " + dir + "s0.sqlite " + dir + "s1.sqlite " + dir +
                        "s2.sqlite -o " + dir + "all.sqlite");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_THAT(m.err, HasSubstr("holds 8 of 8 jobs (8 new)"));
  EXPECT_EQ(Rows(dir + "all.sqlite"), rows);
  // Merging again adds nothing and changes nothing.
  EXPECT_EQ(RunCli("sweep merge " + dir + "s1.sqlite -o " + dir + "all.sqlite").exit_code, 0);
  EXPECT_EQ(Rows(dir + "all.sqlite"), rows);
}

TEST(CliSweep, ResumeSkipsFinishedJobsAndOtherSpecsAreRefused) {
  const std::string dir = TestDir();
  const std::string spec = TinySpec(dir);
  const std::string store = dir + "r.sqlite";
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + store + " -q --shard 0/2").exit_code, 0);
  EXPECT_EQ(Lines(Rows(store)), 5);
  const auto again = RunCli("sweep run " + spec + " --out " + store);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("8 jobs, 4 already in"));
  const std::string rows = Rows(store);
  EXPECT_EQ(Lines(rows), 9);
  const auto done = RunCli("sweep run " + spec + " --out " + store);
  EXPECT_THAT(done.err, HasSubstr("8 already in " + store + ", running 0"));
  // A different spec (one seed) has another hash: run and merge refuse it, nothing is written.
  const std::string other = TinySpec(dir, "other.yaml", 1);
  const auto refused = RunCli("sweep run " + other + " --out " + store + " -q");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("holds results of another sweep spec"));
  EXPECT_EQ(Rows(store), rows);
  ASSERT_EQ(RunCli("sweep run " + other + " --out " + dir + "o.sqlite -q").exit_code, 0);
  const auto mm = RunCli("sweep merge " + store + " " + dir + "o.sqlite -o " + dir + "m.sqlite");
  EXPECT_EQ(mm.exit_code, 2);
  EXPECT_THAT(mm.err, HasSubstr("refusing to merge different sweeps"));
  EXPECT_FALSE(std::filesystem::exists(dir + "m.sqlite"));
}

// A key that only a scenario or robot file held runs end to end: lost_after_updates and the
// laser's dropout; sweep job reproduces a row.
TEST(CliSweep, NewlySweepableKeysRunEndToEnd) {
  const std::string dir = TestDir();
  TinySpec(dir);
  const std::string spec = Write(dir + "keys.yaml",
                                 "scenarios: [tiny.yaml]\n"
                                 "grid:\n  lost_after_updates: [1, 5]\n"
                                 "  laser.dropout: [0, 0.3]\n  duration: [2, 3]\n"
                                 "seeds: [1]\nmetrics: [sim_seconds, wrong_published_scans]\n");
  ASSERT_EQ(RunCli("sweep run " + spec + " --out " + dir + "k.sqlite -q").exit_code, 0);
  const std::string rows = Rows(dir + "k.sqlite");
  EXPECT_EQ(Lines(rows), 9);
  EXPECT_THAT(rows, HasSubstr("\"duration\":2,\"laser.dropout\":0.3,\"lost_after_updates\":5"));
  EXPECT_THAT(rows, HasSubstr("\t2\t0\t"));  // sim_seconds 2, no wrong published scan
  const auto job = RunCli("sweep job " + dir + "k.sqlite 0");
  EXPECT_THAT(job.out, HasSubstr("job 0: tiny.yaml seed 1 duration=2 laser.dropout=0"));
  EXPECT_THAT(job.out, HasSubstr("sim_seconds = 2.000"));
  const auto bad = RunCli("sweep plan " + Write(dir + "bad.yaml",
                                                "scenarios: [tiny.yaml]\n"
                                                "grid: {laser.dropout: [0, 1.5]}\nseeds: [1]\n"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("jinny.yaml"));
  EXPECT_THAT(bad.err, HasSubstr("dropout: expected a number in [0, 1], got '1.5'"));
}

TEST(CliSweep, RefineAddsPointsOnlyAtTheEdgeAndResumes) {
  const std::string dir = TestDir();
  TinySpec(dir);
  const std::string spec = Write(dir + "drop.yaml",
                                 "scenarios: [tiny.yaml]\n"
                                 "grid: {laser.dropout: [0, 0.3]}\n"
                                 "seeds: {from: 1, count: 2}\nmetrics: [max_error_m]\n");
  const std::string store = dir + "d.sqlite";
  const auto r = RunCli("sweep refine " + spec + " --out " + store +
                        " --axis laser.dropout --to 0.1 --max-seeds 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 0 passes, 0.3 fails: 0.2 is added (the lattice point nearest halfway), then 0.1.
  EXPECT_THAT(r.out, HasSubstr("4 jobs of the spec + "));
  EXPECT_THAT(r.out, HasSubstr("50 % edges along laser.dropout: 1"));
  const std::string rows = Rows(store);
  EXPECT_THAT(rows, HasSubstr("\"laser.dropout\":0.2"));
  EXPECT_THAT(rows, Not(HasSubstr("\"laser.dropout\":0.05")));
  // Again: nothing left to do, the same rows.
  const auto again = RunCli("sweep refine " + spec + " --out " + store +
                            " --axis laser.dropout --to 0.1 --max-seeds 2 -q");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
  EXPECT_EQ(Rows(store), rows);
  EXPECT_EQ(
      RunCli("sweep refine " + spec + " --out " + store + " --axis duration --to 1").exit_code, 2);
}

}  // namespace
}  // namespace dsloc
