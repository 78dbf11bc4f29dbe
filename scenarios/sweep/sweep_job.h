// One sweep job: the base scenario with the job's overrides and seed, run closed-loop, its
// expectations checked (including the always-update comparison) and its metrics computed.
// Source: scenarios/sweeps/README.md (sweep schema); scenarios/checked_run.h (`dsloc run`).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "scenarios/closed_loop.h"
#include "scenarios/sweep/sweep_spec.h"

namespace dsloc {

struct SweepJobResult {
  bool pass = true;  // every expectation held
  std::vector<ExpectationResult> checks;
  std::vector<std::optional<double>> metrics;  // one per SweepMetricNames() entry
  std::uint64_t trace_hash = 0;
};

// The scenario a job runs (overrides applied; they were validated by LoadSweepSpec).
RunScenario JobScenario(const RunScenario& base, const SweepPoint& point);
// Owns all of its state: safe to call from several threads or processes at once.
SweepJobResult RunSweepJob(const RunScenario& base, const SweepPoint& point, std::uint64_t seed);

}  // namespace dsloc
