// A closed-loop run with every expectation checked, the always-update comparison included.
// Source: dsloc scenario schema (scenarios/README.md, beats_always_update).
#include "scenarios/checked_run.h"

#include <algorithm>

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
  if (e.beats_always_update) {
    RunOptions plain;
    plain.seed = options.seed;
    plain.status_switching = false;
    const double with = WindowMaxError(run, e);
    const double without = WindowMaxError(RunClosedLoop(scenario, plain), e);
    run.checks.push_back({"max error below the always-update run", with < without,
                          FormatFixed(with, 3) + " m with status switching vs " +
                              FormatFixed(without, 3) + " m without (t in [" +
                              FormatFixed(e.error_from, 0) + ", " +
                              FormatFixed(std::min(e.error_until, run.sim_seconds), 0) + "] s)"});
  }
  return run;
}

bool AllPassed(const std::vector<ExpectationResult>& checks) {
  return std::all_of(checks.begin(), checks.end(),
                     [](const ExpectationResult& c) { return c.pass; });
}

}  // namespace dsloc
