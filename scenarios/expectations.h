// What a scenario asserts about its run (marking sequence in the de-duplicated marking trace,
// pose-error bounds, status-measure peaks, time to convergence); the checker and its report.
// Source: scenarios/README.md (`expect:` keys); markings of Lee & Chung (2006) Figs. 6, 8.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/io/yaml_map.h"

namespace dsloc {

struct MarkingExpectation {
  std::vector<std::string> places;  // all must be marked (a subset of the 7 tokens is allowed)
  double from = 0.0, until = 1e18;  // time window in which the marking must first appear
  bool stay = false;                // and hold from then to the end of the run
  std::string where;                // file:line:col of the entry, for messages
};

struct MeasureExpectation {
  std::string measure;  // corruption_percent | reliability_percent | variance_m2
  std::optional<double> max_above, max_below, min_above, min_below;
  double from = 0.0, until = 1e18;
};

// `published_error: {max_below, max_angle_below_deg, grace_after_kidnap}` (checked beside
// CheckExpectations, scenarios/published_error.h).
struct PublishedErrorBounds {
  double max_below = 0.5;           // m: a published position this far off or more is wrong
  double max_angle_below_deg = 10;  // deg: a published heading this far off or more is wrong
  double grace_after_kidnap = 2.0;  // s after each kidnap whose scans are not judged
};

struct Expectations {
  std::vector<MarkingExpectation> markings;
  std::vector<std::string> never;  // places no update of the run may mark (e.g. P17: unknown)
  // `throughout:` every update inside each entry's window marks all its places (and there is at
  // least one update there); `stay` is unused.
  std::vector<MarkingExpectation> throughout;
  std::optional<double> final_error_below;      // m, published position vs truth at the end
  std::optional<double> final_angle_below_deg;  // deg
  std::optional<double> max_error_below;        // m, over [error_from, error_until]
  double error_from = 0.0, error_until = 1e18;
  std::optional<double> converge_before;      // s, first P16
  std::optional<int> goals_reached_at_least;  // arrivals at behaviour goals (the run checks it)
  std::vector<MeasureExpectation> measures;
  // The max position error inside the pose_error window is lower than in the same run with
  // status switching disabled (always update with the scan, publish the best sample).
  bool beats_always_update = false;
  // Empty: not checked. A scenario file turns it on with the defaults unless it says
  // `published_error: off` (ReadExpectations, LoadRunScenario); Expectations{} leaves it off.
  std::optional<PublishedErrorBounds> published_error;
  // The same comparison, where a tie passes: the max error is at most the always-update run's
  // plus this tie margin (m; 0: an exact tie only). Absent: not checked.
  std::optional<double> not_worse_tie_m;
};

// The localizer's record of one update, as the checker needs it.
struct UpdateRecord {
  double time = 0.0;
  std::vector<std::string> marking;
  double variance_m2 = 0.0, reliability_percent = 0.0, corruption_percent = 0.0;
  std::optional<double> position_error;        // m (none while the position is unknown)
  std::optional<double> position_angle_error;  // rad
};

struct ExpectationResult {
  std::string name;
  bool pass = false;
  std::string detail;  // expected vs actual, readable
  // A failed check: the simulated time (s) from which the run could no longer pass it (the first
  // offending update, or the end of the window it had to happen in); none: judged at the end of
  // the run (e.g. the final error). Not set for passed checks.
  std::optional<double> failed_at_s = std::nullopt;
};

// `valid_places` lists the net's place ids, `categories` its categories (place id lists):
// unknown places and two places of one category in one marking are rejected with the line, and
// so are windows (and converge_before) reaching past the run's `duration` (s).
Expectations ReadExpectations(YamlMap m, const std::vector<std::string>& valid_places,
                              const std::vector<std::vector<std::string>>& categories,
                              double duration = std::numeric_limits<double>::infinity());

// Consecutive identical markings folded into one entry (with the time it first appeared).
struct TimelineEntry {
  double time;
  std::vector<std::string> marking;
};
std::vector<TimelineEntry> Timeline(const std::vector<UpdateRecord>& records);
std::string FormatMarking(const std::vector<std::string>& marking);

// The largest position error inside [from, until] (0 when the position is never known there).
double MaxPositionError(const std::vector<UpdateRecord>& records, double from, double until);

// Checks everything but the always-update comparisons (the caller runs the second run).
std::vector<ExpectationResult> CheckExpectations(const Expectations& e,
                                                 const std::vector<UpdateRecord>& records);

}  // namespace dsloc
