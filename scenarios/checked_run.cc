// A closed-loop run with every expectation checked, the always-update comparison included.
// Source: dsloc scenario schema (scenarios/README.md, beats_always_update and
// not_worse_than_always_update).
#include "scenarios/checked_run.h"

#include <algorithm>
#include <cmath>

#include "sim/trace_format.h"

namespace dsloc {
namespace {

double WindowMaxError(const RunResult& run, const Expectations& e) {
  std::vector<UpdateRecord> updates;
  updates.reserve(run.records.size());
  for (const auto& rec : run.records) updates.push_back(rec.update);
  return MaxPositionError(updates, e.error_from, e.error_until);
}

}  // namespace

RunResult RunAndCheck(const RunScenario& scenario, const RunOptions& options) {
  RunResult run = RunClosedLoop(scenario, options);
  const Expectations& e = scenario.expect;
  if (e.beats_always_update || e.not_worse_tie_m) {
    RunOptions plain;
    plain.seed = options.seed;
    plain.status_switching = false;
    const double with = WindowMaxError(run, e);
    const double without = WindowMaxError(RunClosedLoop(scenario, plain), e);
    const int digits = e.beats_always_update ? 3 : 4;
    const std::string figures = FormatFixed(with, digits) + " m with status switching vs " +
                                FormatFixed(without, digits) + " m without (t in [" +
                                FormatFixed(e.error_from, 0) + ", " +
                                FormatFixed(std::min(e.error_until, run.sim_seconds), 0) + "] s)";
    if (e.beats_always_update) {
      run.checks.push_back({"max error below the always-update run", with < without, figures});
    } else {
      // A tie (the same worst moment in both runs, or a standing robot whose dead reckoning is
      // exact) is not worse; it shows no gain either, and the detail says so.
      const double tie = *e.not_worse_tie_m;
      const bool tied = std::abs(with - without) <= tie;
      run.checks.push_back({"max error not above the always-update run (a tie within " +
                                FormatFixed(tie, 3) + " m counts)",
                            with < without || tied,
                            figures + (tied             ? ": a tie, no gain"
                                       : with < without ? ": lower"
                                                        : ": higher")});
    }
  }
  return run;
}

bool AllPassed(const std::vector<ExpectationResult>& checks) {
  return std::all_of(checks.begin(), checks.end(),
                     [](const ExpectationResult& c) { return c.pass; });
}

}  // namespace dsloc
