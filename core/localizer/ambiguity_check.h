// Whether a converged estimate is the only place that explains the scan: the best match within
// `radius` of it against the best anywhere else on the map (branch-and-bound scan matching).
// Source: beyond Lee & Chung (2006); Hess et al. (2016) global search, Olson (2009) ratio test.
#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/common/random.h"
#include "core/filter/sample_set.h"
#include "core/matching/global_scan_matcher.h"

namespace dsloc {

struct AmbiguityParams {
  bool enabled = true;
  // Rivals scoring below floor x the estimate's own match are not told apart (a check then
  // counts 1 - floor); above it a check counts 1 - rival / own, and a rival at or above the
  // estimate's own score clears the sum.
  double rival_floor = 0.7;
  // The sum of those margins over consecutive checks that confirms a convergence (a sequential
  // test: evidence against every other place, one scan after another).
  double evidence = 0.5;
  double radius = 1.0;  // m: matches farther than this from the estimate are rivals ...
  double angle = 0.52;  // rad: ... or turned farther than this
  // The estimate's own match must lie this close to it (the samples sit on the scan's best pose).
  double agree_xy = 0.3;     // m
  double agree_theta = 0.1;  // rad
  // Checks in a row (one per filter update) that must find the estimate unique.
  int confirmations = 3;
  // Beyond the uniqueness: a convergence is not confirmed while more than this share of the
  // beams read longer than the map allows at the estimate (people only shorten ranges). Meant
  // for exact maps; a real log's map, built from corrected poses, has such beams at the true
  // pose. 100 = off.
  double max_long_percent = 100.0;
  GlobalMatchParams match;
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateAmbiguityParams(const AmbiguityParams& p);

struct AmbiguityVerdict {
  std::optional<MatchCandidate> own;    // best match near the estimate
  std::optional<MatchCandidate> rival;  // best match elsewhere scoring above floor x own
  bool agrees = false;                  // own lies within agree_xy / agree_theta of the estimate
  // rival / own score (NaN without a rival above the floor).
  double RivalRatio() const;
  // What this check adds to the evidence: 1 - max(rival / own, floor); <= 0 (the sum restarts)
  // when the own match disagrees with the estimate or a rival is at least as good.
  double Margin(double rival_floor) const;
};

AmbiguityVerdict CheckAmbiguity(const GlobalScanMatcher& matcher, const std::vector<Vec2>& points,
                                const Pose2& estimate, const AmbiguityParams& p);

// `samples` with every second one drawn again around `rival` (N(0, (agree / 2)^2) in position
// and heading) and all weights equal: the filter then weighs both places with the next scans.
SampleSet WithHalfAtRival(SampleSet samples, const Pose2& rival, const AmbiguityParams& p,
                          Rng& rng);

}  // namespace dsloc
