// `dsloc sim`: one trace hash across processes, a JSONL trace, --help, bad input exiting 2.
// Source: tools/cmd_sim.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

const std::string kHall = std::string(DSLOC_SOURCE_DIR) + "/scenarios/examples/hall_walk.yaml";

std::string HashOf(const std::string& json) {
  std::smatch m;
  const std::regex re("\"trace_hash\":\"([0-9a-f]{16})\"");
  return std::regex_search(json, m, re) ? m[1].str() : "";
}

TEST(CliSim, TwoProcessesGiveTheSameTraceHash) {
  const auto a = RunCli("sim " + kHall + " --duration 6 --json");
  const auto b = RunCli("sim " + kHall + " --duration 6 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_FALSE(HashOf(a.out).empty()) << a.out;
  EXPECT_EQ(HashOf(a.out), HashOf(b.out));
  const auto c = RunCli("sim " + kHall + " --duration 6 --json --seed 8");
  EXPECT_NE(HashOf(a.out), HashOf(c.out));
}

TEST(CliSim, WritesAJsonlTraceWithOneLinePerScan) {
  const std::string trace = ::testing::TempDir() + "cli_trace.jsonl";
  const auto r = RunCli("sim " + kHall + " --duration 3 --trace " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("trace hash"));
  std::ifstream in(trace);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_THAT(line, HasSubstr("\"tick\":"));
    EXPECT_THAT(line, HasSubstr("\"true\":["));
    EXPECT_THAT(line, HasSubstr("\"odom\":["));
  }
  EXPECT_EQ(lines, 30);
}

TEST(CliSim, HelpExitsZero) {
  const auto r = RunCli("sim --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("--trace"));
  EXPECT_EQ(RunCli("--help").exit_code, 0);
}

TEST(CliSim, BadInputExitsTwoWithFileAndKey) {
  const std::string bad = ::testing::TempDir() + "bad_scenario.yaml";
  std::ofstream(bad) << "world: " << DSLOC_SOURCE_DIR
                     << "/sim/worlds/office.yaml\nrobot: " << DSLOC_SOURCE_DIR
                     << "/robots/psr1.yaml\nstart: [2, 6, 0]\nspeed: 3\n";
  const auto r = RunCli("sim " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad_scenario.yaml:4:1: speed: unknown key"));
  EXPECT_EQ(RunCli("sim /does/not/exist.yaml").exit_code, 2);
  EXPECT_EQ(RunCli("sim").exit_code, 2);
  EXPECT_EQ(RunCli("sim " + kHall + " --duration -3").exit_code, 2);
  EXPECT_EQ(RunCli("sim " + kHall + " --seed abc").exit_code, 2);
  EXPECT_EQ(RunCli("frobnicate").exit_code, 2);
}

TEST(CliSim, UnwritableTraceExitsTwoAndLeavesExistingFilesAlone) {
  const auto r = RunCli("sim " + kHall + " --duration 1 --trace /no/such/dir/t.jsonl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/no/such/dir/t.jsonl"));
  // A good trace file survives a failing run that names it (the scenario is bad here).
  const std::string keep = ::testing::TempDir() + "keep.jsonl";
  std::ofstream(keep) << "precious\n";
  EXPECT_EQ(RunCli("sim /does/not/exist.yaml --trace " + keep).exit_code, 2);
  std::ifstream in(keep);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "precious");
}

}  // namespace
}  // namespace dsloc
