// The figures of one closed-loop run that `dsloc run` prints and a sweep keeps: final and worst
// position error, heading error, first P16, status-measure extremes, skipped updates, and the
// error of the published pose (P16 scans).
// Source: dsloc scenario schema (scenarios/README.md); Lee & Chung (2006) Sec. III status measures.
#pragma once

#include <optional>

#include "scenarios/closed_loop.h"
#include "scenarios/published_error.h"

namespace dsloc {

// Every optional is empty when the run has no value for it (never published a position, never
// measured the corruption ratio, no update at all): "no value" is never written as 0.
struct RunMetrics {
  std::optional<double> final_error_m;          // published position vs truth, last update
  std::optional<double> final_angle_error_deg;  // |heading error|, last update
  double max_error_m = 0.0;                     // RunResult::max_error
  std::optional<double> first_p16_s;
  std::optional<double> max_corruption_percent;   // over the finite measurements
  std::optional<double> min_reliability_percent;  // over the finite measurements
  std::optional<double> skipped_update_percent;   // updates marking P11
  double sim_seconds = 0.0;
  PublishedErrorFigures published;  // RunResult::published
};

RunMetrics MeasureRun(const RunResult& r);

}  // namespace dsloc
