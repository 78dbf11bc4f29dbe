// Runs one sweep job and checks its expectations.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); scenarios/README.md
// (beats_always_update).
#include "scenarios/sweep/sweep_job.h"

#include <stdexcept>

#include "scenarios/checked_run.h"
#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
RunScenario JobScenario(const RunScenario& base, const SweepPoint& point) {
  OverrideResult r = ApplyPoint(base, point);
  if (!r.error.empty()) throw std::invalid_argument(FormatPoint(point) + ": " + r.error);
  return std::move(r.scenario);
}

SweepJobResult RunSweepJob(const RunScenario& base, const SweepPoint& point, std::uint64_t seed) {
  RunOptions options;
  options.seed = seed;
  const RunResult run = RunAndCheck(JobScenario(base, point), options);
  SweepJobResult out;
  out.checks = run.checks;
  out.pass = AllPassed(run.checks);
  out.metrics = ComputeSweepMetrics(run);
  out.trace_hash = run.trace_hash;
  return out;
}

}  // namespace dsloc
