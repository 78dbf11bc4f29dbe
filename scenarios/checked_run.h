// A closed-loop run with every expectation of its scenario checked (`beats_always_update` too):
// what `dsloc run` and a sweep job both run.
// Source: scenarios/README.md (`expect:` keys); Lee & Chung (2006) Fig. 8 (with/without scheme).
#pragma once

#include <vector>

#include "scenarios/closed_loop.h"

namespace dsloc {

// RunClosedLoop(scenario, options), and when the scenario expects beats_always_update (or
// not_worse_than_always_update) a second run with the same seed and status switching off (no
// callbacks) whose max position error over the pose_error window must be larger (or not
// smaller); that check is appended to the result's checks.
RunResult RunAndCheck(const RunScenario& scenario, const RunOptions& options = {});

// Every check passed (true for none).
bool AllPassed(const std::vector<ExpectationResult>& checks);

}  // namespace dsloc
