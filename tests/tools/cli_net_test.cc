// `dsloc net`: DOT with a given marking, PNML to a file, bad markings and flags exiting 2.
// Source: tools/cmd_net.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

TEST(CliNet, DotShowsTheGivenMarkingAndIsDeterministic) {
  const auto a = RunCli("net --dot --marking P2,P3,P5,P7,P10,P12,P16");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr("digraph"));
  EXPECT_EQ(a.out, RunCli("net --dot --marking P2,P3,P5,P7,P10,P12,P16").out);
  EXPECT_NE(a.out, RunCli("net --dot").out);  // the initial marking (Fig. 6a) differs
}

TEST(CliNet, PnmlToFile) {
  const std::string path = ::testing::TempDir() + "net.pnml";
  ASSERT_EQ(RunCli("net --pnml -o " + path).exit_code, 0);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_THAT(ss.str(), HasSubstr("<pnml"));
  EXPECT_THAT(ss.str(), HasSubstr("initialMarking"));
}

TEST(CliNet, BadMarkingsAndFlagsExitTwo) {
  auto r = RunCli("net --dot --marking P2,P3,P5,P7,P10,P12,P18");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown place 'P18'"));
  r = RunCli("net --dot --marking P1,P2,P3,P5,P7,P10,P12,P16");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("one token per category"));
  EXPECT_EQ(RunCli("net").exit_code, 2);
  EXPECT_EQ(RunCli("net --dot --pnml").exit_code, 2);
  EXPECT_EQ(RunCli("net --dot --net /missing/net.yaml").exit_code, 2);
}

}  // namespace
}  // namespace dsloc
