// The figures of one closed-loop run.
// Source: dsloc scenario schema; Lee & Chung (2006) Sec. III status measures.
#include "scenarios/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/petri/localization_net.h"

namespace dsloc {

RunMetrics MeasureRun(const RunResult& r) {
  RunMetrics m;
  int skipped = 0;
  for (const auto& rec : r.records) {
    const UpdateRecord& u = rec.update;
    if (std::isfinite(u.corruption_percent)) {
      m.max_corruption_percent =
          std::max(m.max_corruption_percent.value_or(u.corruption_percent), u.corruption_percent);
    }
    if (std::isfinite(u.reliability_percent)) {
      m.min_reliability_percent = std::min(
          m.min_reliability_percent.value_or(u.reliability_percent), u.reliability_percent);
    }
    if (std::find(u.marking.begin(), u.marking.end(), net_place::kSkipUpdate) != u.marking.end())
      ++skipped;
  }
  if (!r.records.empty()) {
    m.final_error_m = r.records.back().update.position_error;
    const auto a = r.records.back().update.position_angle_error;
    if (a) m.final_angle_error_deg = std::abs(*a) * 180.0 / std::numbers::pi;
    m.skipped_update_percent = 100.0 * skipped / static_cast<double>(r.records.size());
  }
  m.max_error_m = r.max_error;
  m.first_p16_s = r.first_p16;
  m.sim_seconds = r.sim_seconds;
  m.published = r.published;
  return m;
}

}  // namespace dsloc
