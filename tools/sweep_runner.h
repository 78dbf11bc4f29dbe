// Runs the pending jobs of a sweep on N forked worker processes that take jobs from a shared
// counter and commit each result to the store themselves; progress with ETA on stderr.
// Source: POSIX fork/waitpid, Linux prctl(PR_SET_PDEATHSIG); dsloc determinism rules.
#pragma once

#include <string>
#include <vector>

#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_spec.h"
#include "tools/sweep_store.h"

namespace dsloc::cli {

struct SweepRunStats {
  int finished = 0;           // jobs committed by this run
  double wall_seconds = 0.0;  // of the whole run
  double job_seconds = 0.0;   // sum of the jobs' own wall times
  bool failed = false;        // a worker died or threw
};

// `bases[i]` is the loaded scenario spec.scenarios[i]. Every worker owns its scenario copies,
// simulation and SQLite connection; nothing is shared but the job counter.
SweepRunStats RunSweepWorkers(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                              const std::vector<SweepJob>& pending, const std::string& store_path,
                              int workers, bool progress);

}  // namespace dsloc::cli
