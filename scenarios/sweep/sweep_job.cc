// Runs one sweep job and checks its expectations.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); scenarios/README.md
// (beats_always_update).
#include "scenarios/sweep/sweep_job.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "scenarios/sweep/sweep_metrics.h"
#include "scenarios/sweep/sweep_overrides.h"

namespace dsloc {
namespace {

double WindowMaxError(const RunResult& run, const Expectations& e) {
  std::vector<UpdateRecord> updates;
  updates.reserve(run.records.size());
  for (const auto& rec : run.records) updates.push_back(rec.update);
  return MaxPositionError(updates, e.error_from, e.error_until);
}

std::string Metres(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f m", v);
  return buf;
}

}  // namespace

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
  const RunScenario s = JobScenario(base, job);
  RunOptions options;
  options.seed = job.seed;
  const RunResult run = RunClosedLoop(s, options);
  SweepJobResult out;
  out.checks = run.checks;
  if (s.expect.beats_always_update) {
    RunOptions plain = options;
    plain.status_switching = false;
    const double with = WindowMaxError(run, s.expect);
    const double without = WindowMaxError(RunClosedLoop(s, plain), s.expect);
    out.checks.push_back(
        {"max error below the always-update run", with < without,
         Metres(with) + " with status switching vs " + Metres(without) + " without"});
  }
  for (const auto& c : out.checks) out.pass = out.pass && c.pass;
  out.metrics = ComputeSweepMetrics(run);
  out.trace_hash = run.trace_hash;
  return out;
}

}  // namespace dsloc
