// Runs the pending jobs of a sweep on N forked worker processes that take jobs from a shared
// counter and commit each result to the store themselves; progress reported to a callback.
// Source: POSIX fork/waitpid, Linux prctl(PR_SET_PDEATHSIG); README.md (Determinism).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_spec.h"
#include "scenarios/sweep/sweep_store.h"

namespace dsloc {

struct SweepRunStats {
  int finished = 0;           // jobs committed by this run
  double wall_seconds = 0.0;  // of the whole run
  double job_seconds = 0.0;   // sum of the jobs' own wall times
  bool failed = false;        // a worker died or threw
};

// Called by the parent while the workers run, each time the count of finished jobs changed
// (polled every 50 ms), and once more with `last` set when they all exited.
using SweepProgress = std::function<void(int done, int total, double elapsed_s, bool last)>;

// `bases[i]` is the loaded scenario spec.scenarios[i]. Every worker owns its scenario copies,
// simulation and SQLite connection; nothing is shared but the job counter.
SweepRunStats RunSweepWorkers(const SweepSpec& spec, const std::vector<RunScenario>& bases,
                              const std::vector<SweepJob>& pending, const std::string& store_path,
                              int workers, const SweepProgress& progress);

}  // namespace dsloc
