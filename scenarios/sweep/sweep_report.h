// Summaries of a sweep store: per scenario, parameter and value, the success rate and 10/50/90 %
// quantiles (linear interpolation) of every kept metric, as a text table and as CSV.
// Source: scenarios/sweeps/README.md (sweep schema, store); Hyndman & Fan (1996), definition 7.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenarios/sweep/sweep_store.h"

namespace dsloc {

struct MetricQuantiles {
  int n = 0;  // jobs with a value
  double p10 = 0.0, p50 = 0.0, p90 = 0.0;
};

struct SweepGroup {
  std::string scenario;
  std::string parameter;  // "(none)" when the sweep overrides nothing
  double value = 0.0;
  int jobs = 0;
  int passed = 0;
  std::vector<MetricQuantiles> metrics;  // one per SweepMeta::metrics entry
  double SuccessPercent() const { return jobs ? 100.0 * passed / jobs : 0.0; }
};

// Groups in scenario order (first job id), then parameter name, then value (ascending).
std::vector<SweepGroup> SummarizeSweep(const SweepMeta& meta, const std::vector<SweepRow>& rows);
MetricQuantiles Quantiles(std::vector<double> values);
std::string SweepReportTable(const SweepMeta& meta, const std::vector<SweepGroup>& groups);
std::string SweepReportCsv(const SweepMeta& meta, const std::vector<SweepGroup>& groups);

}  // namespace dsloc
