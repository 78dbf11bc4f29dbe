// A closed-loop run with every expectation of its scenario checked, the comparison with the
// always-update run (`beats_always_update`) included: what `dsloc run` and a sweep job both run.
// Source: dsloc scenario schema (scenarios/README.md); Lee & Chung (2006) Fig. 8 (with and
// without the discrete-status scheme).
#pragma once

#include <vector>

#include "scenarios/closed_loop.h"

namespace dsloc {

// RunClosedLoop(scenario, options), and when the scenario expects beats_always_update a second
// run with the same seed and status switching off (no callbacks) whose max position error over
// the pose_error window must be larger; that check is appended to the result's checks.
RunResult RunAndCheck(const RunScenario& scenario, const RunOptions& options = {});

// Every check passed (true for none).
bool AllPassed(const std::vector<ExpectationResult>& checks);

}  // namespace dsloc
