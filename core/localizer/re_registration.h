// Re-registration of a published estimate that the scan stopped supporting: the best match in a
// small window around it, taken when the paper's reliability measure there beats the estimate's.
// Source: beyond Lee & Chung (2006); Olson (2009) correlative matching in a search window.
#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/filter/sample_set.h"
#include "core/matching/global_scan_matcher.h"

namespace dsloc {

// When the odometry carries the samples away from the robot (wheels spinning, a frozen encoder),
// the scan stops agreeing with the dead-reckoning pose (the last published position moved by the
// odometry) while the samples follow the odometry. When fewer than `below_reliability` percent
// of the beams agree with that pose, it is matched again in a window of +-window_xy,
// +-window_theta around it; the match replaces it when the reliability at the match is at least
// `gain` percentage points higher.
struct ReRegistrationParams {
  bool enabled = true;
  double below_reliability = 90.0;  // %
  double gain = 10.0;               // percentage points
  double window_xy = 0.6;           // m
  // While the odometry reports motion, a match closer to the pose than this is left to the
  // filter update: a scan taken a moment before its odometry (a delayed scan) disagrees with it
  // by the motion in between, and taking such a match makes the estimate lag (in the heading
  // most, while the robot turns). While the odometry reports none (standing, a frozen encoder)
  // any offset counts; so it does when the scan counts as dynamic at the pose within
  // `fault_scans` scans of a match taken, any match, or of a blind scan (a delayed scan lags by
  // a near, steady offset that seldom gets a match taken; slipping wheels drift past min_offset
  // again and again; after a blackout the update is skipped while the scan counts as dynamic).
  double min_offset = 0.25;  // m
  int fault_scans = 10;      // 0: the near match on a dynamic scan is never taken
  // Not within this many scans after the scene counted as dynamic (t4): right after a crowd the
  // people still near explain the disagreement, not the odometry.
  int after_dynamic_scans = 20;
  double window_theta = 8.0 * std::numbers::pi / 180.0;  // rad
  // A blackout (blind scans) counts as a pause of the evidence, after which the dead-reckoning
  // pose is matched again as after a published scan, only while the odometry reported at most
  // this much travel since the first blind scan: the window's 0.6 m at a drift of 10 % of the
  // distance. After a longer one the pose is left to the lost detector and the global search.
  double max_blind_m = 6.0;  // m; 0: blind scans never count so
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateReRegistrationParams(const ReRegistrationParams& p);

// The odometry increment of one scan is no motion (below 1 mm and 0.06 deg).
bool Still(const Pose2& moved);

// The best match of `points` (base_link) in the window around `estimate`; none when no pose of
// the window scores above 0.
std::optional<Pose2> WindowMatch(const GlobalScanMatcher& matcher, const std::vector<Vec2>& points,
                                 const Pose2& estimate, const ReRegistrationParams& p);

// How the match relates to the estimate: the paper's reliability at both (%), the match's
// distance from the estimate (m), whether the odometry reported no motion, whether the scan
// counts as dynamic at the estimate (its corruption ratio above the threshold of t4), and whether
// a match was taken or a scan was blind within the last fault_scans scans (the odometry or the
// laser was just seen failing).
struct MatchEvidence {
  double match_reliability = 0.0;
  double estimate_reliability = 0.0;
  double offset = 0.0;
  bool still = false;
  bool dynamic_at_estimate = false;
  bool recent_fault = false;
};

// Whether the match is taken: it gains `gain` points, and the robot is still, or the match lies
// at least min_offset away, or the odometry was caught failing a moment ago and refusing the
// match would cost the published position (the scan counts as dynamic at the estimate, so the
// net would leave P16 for dead reckoning on the very odometry the scan contradicts).
bool Supersedes(const MatchEvidence& e, const ReRegistrationParams& p);

// `samples` moved rigidly so that `from` lands on `to` (weights kept): the cloud's shape, which
// the filter built from the scans so far, moves with the estimate.
SampleSet Carried(SampleSet samples, const Pose2& from, const Pose2& to);

}  // namespace dsloc
