// Runs one sweep job and checks its expectations.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); scenarios/README.md
// (beats_always_update).
#include "scenarios/sweep/sweep_job.h"

#include <stdexcept>

#include "scenarios/checked_run.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
RunScenario JobScenario(const RunScenario& base, const SweepJob& job) {
  RunScenario s = base;
  for (const auto& [name, value] : job.point) {
    OverrideResult r = ApplyOverride(std::move(s), name, value);
    if (!r.error.empty()) throw std::invalid_argument(name + ": " + r.error);
    s = std::move(r.scenario);
  }
  return s;
}

SweepJobResult RunSweepJob(const RunScenario& base, const SweepJob& job) {
  RunOptions options;
  options.seed = job.seed;
  const RunResult run = RunAndCheck(JobScenario(base, job), options);
  SweepJobResult out;
  out.checks = run.checks;
  out.pass = AllPassed(run.checks);
  out.metrics = ComputeSweepMetrics(run);
  out.trace_hash = run.trace_hash;
  return out;
}

}  // namespace dsloc
