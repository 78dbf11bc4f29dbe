// How wrong the published pose was: the position and heading error of every scan whose marking
// holds P16 (the localizer's pose is published), the bounds a run asserts, and the check.
// Source: Lee & Chung (2006) Fig. 3 set 7 (P16: position from the localizer); scenarios/README.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenarios/expectations.h"
#include "sim/trace_format.h"

namespace dsloc {

// Every optional is empty when no scan was judged (never published, or only inside a grace).
struct PublishedErrorFigures {
  int published_scans = 0;  // scans holding P16 outside the grace after a kidnap
  int grace_scans = 0;      // scans holding P16 inside it (not judged)
  int wrong_published_scans = 0;
  std::optional<double> worst_error_m;
  std::optional<double> worst_angle_deg;
  std::optional<double> worst_error_at_s;  // when the worst position error was published
  std::optional<double> first_correct_s;   // the first judged P16 scan within both bounds
  int p16_left_count = 0;  // marking went from holding P16 to not holding it (every scan)
  std::optional<double> first_wrong_s;  // the first judged P16 scan outside a bound
};

// One function for closed-loop runs (truth) and replays (reference poses): `records` in time
// order, their position errors against the truth; `kidnap_times` in s.
PublishedErrorFigures MeasurePublishedError(const std::vector<UpdateRecord>& records,
                                            const PublishedErrorBounds& bounds,
                                            const std::vector<double>& kidnap_times = {});

// Passes when no judged published scan is wrong (also when none was published).
ExpectationResult CheckPublishedError(const PublishedErrorFigures& figures,
                                      const PublishedErrorBounds& bounds);

// The figures as `dsloc run` and `dsloc replay` print them: one line, and the JSON keys
// published_scans, wrong_published_scans, worst_published_error_m, worst_published_angle_deg,
// first_correct_publication_s, p16_left_count (null where no scan was judged) added to `j`.
std::string DescribePublishedError(const PublishedErrorFigures& figures);
void AddPublishedErrorJson(const PublishedErrorFigures& figures, Json& j);

}  // namespace dsloc
