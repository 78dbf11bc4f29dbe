// The metrics a sweep can keep per job, computed from one closed-loop run.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); metrics of `dsloc run`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenarios/closed_loop.h"

namespace dsloc {

// In the order ComputeSweepMetrics returns them.
const std::vector<std::string>& SweepMetricNames();
// One value per SweepMetricNames() entry; none where the run has no value (e.g. never P16).
std::vector<std::optional<double>> ComputeSweepMetrics(const RunResult& r);

}  // namespace dsloc
