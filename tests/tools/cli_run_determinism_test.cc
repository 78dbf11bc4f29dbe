// `dsloc run --check-determinism` end to end on a 2 s scenario: two runs in separate processes
// give identical traces (exit 0, human and JSON output); it refuses --seeds and --trace (exit 2).
// The "differ" path is tested on stand-in programs (tests/scenarios/determinism_check_test.cc)
// and on inline traces (tests/sim/trace_diff_test.cc): dsloc itself never differs.
// Source: README.md (Determinism); scenarios/determinism_check.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "tests/support/cli_run.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

std::string Tiny() {
  return testing_files::OfficeScenario("determinism_tiny.yaml", 2,
                                       "expect:\n  pose_error: {final_below: 0.5}\n");
}

TEST(CliRunDeterminism, TwoProcessesGiveIdenticalTraces) {
  const auto r = RunCli("run " + Tiny() + " --seed 3 --check-determinism");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("seed 3"));
  EXPECT_THAT(r.out, HasSubstr("IDENTICAL"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex("two runs in separate processes: ([0-9]+) and ([0-9]+) trace rows")))
      << r.out;
  EXPECT_GT(std::stoi(m[1].str()), 0);
  EXPECT_EQ(m[1].str(), m[2].str());
}

TEST(CliRunDeterminism, JsonSaysIdenticalWithTheRowCounts) {
  const auto r = RunCli("run " + Tiny() + " --check-determinism --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["identical"], true);
  EXPECT_GT(j["rows"][0].get<int>(), 0);
  EXPECT_EQ(j["rows"][0], j["rows"][1]);
  EXPECT_FALSE(j.contains("first_difference"));
}

TEST(CliRunDeterminism, RefusesSeedsAndTrace) {
  for (const std::string extra : {"--seeds 1-2", "--trace x.jsonl"}) {
    const auto r = RunCli("run " + Tiny() + " --check-determinism " + extra);
    EXPECT_EQ(r.exit_code, 2) << extra;
    EXPECT_THAT(r.err, HasSubstr("--check-determinism: not with")) << extra;
  }
  const auto bad = RunCli("run /nonexistent-dsloc.yaml --check-determinism");
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
}  // namespace dsloc
