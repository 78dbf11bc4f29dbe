// The always-update comparisons of a checked run: beats and not-worse with its tie margin.
// Source: scenarios/checked_run.h.
#include "scenarios/checked_run.h"

#include <gtest/gtest.h>

#include <string>

namespace dsloc {
namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The tie margin decides the verdict, and the detail says which way the comparison went.
TEST(CheckedRun, NotWorseThanAlwaysUpdateCountsATieAndSaysSo) {
  RunScenario s = LoadRunScenario(DSLOC_SOURCE_DIR "/scenarios/paper/psr2_delivery.yaml");
  s.sim.duration = 2.0;
  s.expect = Expectations{};
  s.expect.not_worse_tie_m = 0.0;
  RunOptions o;
  o.seed = 2;
  const RunResult exact = RunAndCheck(s, o);
  ASSERT_EQ(exact.checks.size(), 1u);
  const ExpectationResult& c = exact.checks[0];
  EXPECT_EQ(c.name, "max error not above the always-update run (a tie within 0.000 m counts)");
  const bool lower_or_tie = EndsWith(c.detail, ": lower") || EndsWith(c.detail, ": a tie, no gain");
  EXPECT_EQ(c.pass, lower_or_tie) << c.detail;
  EXPECT_EQ(!c.pass, EndsWith(c.detail, ": higher")) << c.detail;
  // A margin larger than any error makes every comparison a tie, which passes.
  s.expect.not_worse_tie_m = 100.0;
  const RunResult wide = RunAndCheck(s, o);
  ASSERT_EQ(wide.checks.size(), 1u);
  EXPECT_TRUE(wide.checks[0].pass);
  EXPECT_TRUE(EndsWith(wide.checks[0].detail, "s): a tie, no gain")) << wide.checks[0].detail;
  EXPECT_EQ(wide.trace_hash, exact.trace_hash);  // the comparison is a second run
}

}  // namespace
}  // namespace dsloc
