// `dsloc run`: exit 0 or 1 by the expectations, JSON and trace output, bad input exiting 2.
// Source: tools/cmd_run.h.
#include "tests/support/cli_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

std::string Scenario(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << "world: " << DSLOC_SOURCE_DIR
                      << "/sim/worlds/office.yaml\nrobot: " << DSLOC_SOURCE_DIR
                      << "/robots/psr2.yaml\nstart: [3.0, 2.5, 0]\n"
                      << "duration: 3\nlocalization: {initial_pose: known}\n"
                      << body;
  return path;
}

TEST(CliRun, PassingAndFailingExpectationsGiveExitZeroAndOne) {
  const auto ok = RunCli("run " + Scenario("ok.yaml", "expect:\n  markings: [{places: [P16]}]\n"));
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("PASS marking sequence"));
  EXPECT_THAT(ok.out, HasSubstr("[P2,P3,P5,P7,P10,P12,P16]"));
  // P13 (random motion) never happens with a known pose in a static office.
  const auto bad =
      RunCli("run " + Scenario("bad.yaml", "expect:\n  markings: [{places: [P13]}]\n"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.out, HasSubstr("FAIL marking sequence: expected [P13]"));
}

TEST(CliRun, JsonAndTrace) {
  const std::string trace = ::testing::TempDir() + "run.jsonl";
  const auto r = RunCli("run " + Scenario("j.yaml", "") + " --json --trace " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\"timeline\":["));
  EXPECT_THAT(r.out, HasSubstr("\"trace_hash\":\""));
  std::ifstream in(trace);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    EXPECT_THAT(line, HasSubstr("\"marking\":[\"P"));
  }
  EXPECT_EQ(n, 30);
  // Same seed, same hash; another seed, another hash.
  auto hash = [](const std::string& out) {
    const auto at = out.find("\"trace_hash\":\"");
    return at == std::string::npos ? std::string() : out.substr(at + 14, 16);
  };
  EXPECT_FALSE(hash(r.out).empty());
  EXPECT_EQ(hash(r.out), hash(RunCli("run " + Scenario("j.yaml", "") + " --json").out));
  EXPECT_NE(hash(r.out), hash(RunCli("run " + Scenario("j.yaml", "") + " --json --seed 2").out));
}

TEST(CliRun, BadPlacesAndKeysExitTwoWithTheLine) {
  auto r = RunCli("run " + Scenario("p.yaml", "expect:\n  markings: [{places: [P2, P18]}]\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("p.yaml:7:"));
  EXPECT_THAT(r.err, HasSubstr("'P18' is not one"));
  r = RunCli("run " + Scenario("i.yaml", "expect:\n  markings: [{places: [P9, P10]}]\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("a possible marking"));
  r = RunCli("run " + Scenario("g.yaml", "behaviour: {goals: [[12.0, 2.5]]}\n"));  // in a wall
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("g.yaml: behaviour.goals[0]: (12.00, 2.50) is outside the map"));
  r = RunCli("run " + Scenario("k.yaml", "behavior: {}\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("behavior: unknown key"));
}

}  // namespace
}  // namespace dsloc
