// Sweep metrics from the records of one closed-loop run.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); Lee & Chung (2006) status measures.
#include "scenarios/sweep/sweep_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
  };
  return names;
}

std::vector<std::optional<double>> ComputeSweepMetrics(const RunResult& r) {
  std::optional<double> final_error, final_angle, max_corruption, min_reliability;
  int skipped = 0;
  for (const auto& rec : r.records) {
    const UpdateRecord& u = rec.update;
    if (std::isfinite(u.corruption_percent)) {
      max_corruption =
          std::max(max_corruption.value_or(u.corruption_percent), u.corruption_percent);
    }
    if (std::isfinite(u.reliability_percent)) {
      min_reliability =
          std::min(min_reliability.value_or(u.reliability_percent), u.reliability_percent);
    }
    if (std::find(u.marking.begin(), u.marking.end(), "P11") != u.marking.end()) ++skipped;
  }
  if (!r.records.empty()) {
    final_error = r.records.back().update.position_error;
    const auto a = r.records.back().update.position_angle_error;
    if (a) final_angle = std::abs(*a) * 180.0 / std::numbers::pi;
  }
  const std::optional<double> skipped_percent =
      r.records.empty()
          ? std::nullopt
          : std::optional<double>(100.0 * skipped / static_cast<double>(r.records.size()));
  return {final_error,    final_angle,     r.max_error,     r.first_p16,
          max_corruption, min_reliability, skipped_percent, r.sim_seconds};
}

}  // namespace dsloc
