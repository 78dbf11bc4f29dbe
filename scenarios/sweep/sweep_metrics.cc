// Sweep metrics from the records of one closed-loop run.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); Lee & Chung (2006) status measures.
#include "scenarios/sweep/sweep_metrics.h"

#include "scenarios/run_metrics.h"

namespace dsloc {

const std::vector<std::string>& SweepMetricNames() {
  static const std::vector<std::string> names = {
      "final_error_m",
      "final_angle_error_deg",
      "max_error_m",
      "first_p16_s",
      "max_corruption_percent",
      "min_reliability_percent",
      "skipped_update_percent",
      "sim_seconds",
      "wrong_published_scans",
      "first_correct_p16_s",
  };
  return names;
}

std::vector<std::optional<double>> ComputeSweepMetrics(const RunResult& r) {
  const RunMetrics m = MeasureRun(r);
  return {m.final_error_m,
          m.final_angle_error_deg,
          m.max_error_m,
          m.first_p16_s,
          m.max_corruption_percent,
          m.min_reliability_percent,
          m.skipped_update_percent,
          m.sim_seconds,
          static_cast<double>(m.published.wrong_published_scans),
          m.published.first_correct_s};
}

}  // namespace dsloc
