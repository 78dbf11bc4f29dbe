// `dsloc run --seeds`: a line per failing seed with the command reproducing it, the pass count,
// exit 0/1 by --min-pass, output independent of --jobs, bad options exit 2.
// Source: README.md (`dsloc run --seeds`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing_cli::RunCli;

std::string Scenario(const std::string& name, const std::string& body) {
  return testing_files::OfficeScenario(name, 2, body);
}

TEST(CliRunSeeds, PassCountFailingSeedsAndMinPass) {
  const std::string ok = Scenario("seeds_ok.yaml", "");
  auto r = RunCli("run " + ok + " --seeds 1-3 --jobs 2");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("== seeds_ok  (" + ok + ", seeds 1-3)"));
  EXPECT_THAT(r.out, HasSubstr("3/3 seeds pass (at least 3 required): PASS"));
  EXPECT_THAT(r.out, HasSubstr("published (P16) over 3 seeds: 0 of "));
  EXPECT_THAT(r.out, Not(HasSubstr("FAIL")));
  EXPECT_THAT(r.err, HasSubstr("[3/3] seeds_ok seed "));                      // progress
  EXPECT_EQ(RunCli("run " + ok + " --seeds 1-3 --min-pass 2").exit_code, 0);  // below the count
  // P13 (random motion) never happens with a known pose in a static office: every seed fails.
  const std::string bad = Scenario("seeds_bad.yaml", "expect:\n  markings: [{places: [P13]}]\n");
  r = RunCli("run " + bad + " --seeds 1,2,3");
  EXPECT_EQ(r.exit_code, 1);
  for (const char* seed : {"1", "2", "3"}) {
    EXPECT_THAT(r.out, HasSubstr(std::string("  FAIL seed ") + seed + ": dsloc run " + bad +
                                 " --seed " + seed + "  [marking sequence]"));
  }
  EXPECT_THAT(r.out, HasSubstr("0/3 seeds pass (at least 3 required): FAIL"));
  EXPECT_EQ(RunCli("run " + bad + " --seeds 1-3 --min-pass 1").exit_code, 1);  // above the count
  r = RunCli("run " + bad + " --seeds 1-3 --min-pass 0");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("0/3 seeds pass (at least 0 required): PASS"));
  // The reproducing command gives that seed's verdict.
  EXPECT_EQ(RunCli("run " + bad + " --seed 2").exit_code, 1);
}

TEST(CliRunSeeds, JsonIsOneObjectAndTheSameForAnyJobs) {
  const std::string ok = Scenario("seeds_json.yaml", "");
  const auto one = RunCli("run " + ok + " --seeds 1-3 --json");
  const auto two = RunCli("run " + ok + " --seeds 1-3 --json --jobs 3");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const auto j = nlohmann::json::parse(one.out);
  EXPECT_EQ(j["seed_count"], 3);
  EXPECT_EQ(j["pass"], true);
  ASSERT_EQ(j["scenarios"].size(), 1u);
  const auto& s = j["scenarios"][0];
  EXPECT_EQ(s["passed"], 3);
  EXPECT_EQ(s["min_pass"], 3);
  ASSERT_EQ(s["runs"].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto& run = s["runs"][k];
    EXPECT_EQ(run["seed"], k + 1);
    EXPECT_EQ(run["reproduce"], "dsloc run " + ok + " --seed " + std::to_string(k + 1));
    EXPECT_GT(run["published_scans"].get<int>(), 0);
    EXPECT_EQ(run["wrong_published_scans"], 0);
    // The seed's trace hash is the one `dsloc run --seed N` gives.
    const auto single =
        nlohmann::json::parse(RunCli("run " + ok + " --json --seed " + std::to_string(k + 1)).out);
    EXPECT_EQ(run["trace_hash"], single["trace_hash"]);
    EXPECT_EQ(run["worst_published_error_m"], single["worst_published_error_m"]);
  }
}

TEST(CliRunSeeds, BadOptionsExitTwo) {
  const std::string ok = Scenario("seeds_opts.yaml", "");
  for (const std::string& args : {"--seeds 1-3 --seed 2", "--seeds 1-3 --trace t.jsonl", "--jobs 2",
                                  "--min-pass 1", "--seeds 3-1", "--seeds 1-3 --min-pass 4",
                                  "--seeds 1-3 --jobs 0", "--seeds 1-100001", "--seeds a"}) {
    const auto r = RunCli("run " + ok + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_THAT(r.err, HasSubstr("dsloc: error: --")) << args;
  }
}

}  // namespace
}  // namespace dsloc
