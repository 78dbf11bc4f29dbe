// The localizer's checks beyond the paper: ambiguity, re-registration, read-through, samples.
// Source: core/LOCALIZER.md; Hess et al. (2016); Thrun et al., PR Table 8.3 (Augmented MCL).
#include <memory>
#include <optional>
#include <vector>

#include "core/localizer/discrete_status_localizer.h"
#include "core/localizer/re_registration.h"
#include "core/status/status_measures.h"

namespace dsloc {

void DiscreteStatusLocalizer::ResetConfirmation() {
  confirmed_ = checked_ = false;
  unique_streak_ = 0;
  evidence_ = 0.0;
}

bool DiscreteStatusLocalizer::Confirmable() const {
  const AmbiguityParams& a = params_.ambiguity;
  return unique_streak_ >= a.confirmations && evidence_ >= a.evidence;
}

// Beyond the paper: a reliable local estimate (P5 and P7) takes no random samples. A sensor that
// loses returns lowers the average similarity as a lost robot does, and Augmented MCL's samples,
// drawn where the scan fits, then sit at look-alike places and lift v(s) of eq. (7) past the
// global threshold while the estimate is right. When the estimate fails, reliability drops (P8)
// and the samples come again; the lost detector spreads them all.
FreshSamples DiscreteStatusLocalizer::RandomSamples(const Observation& obs) {
  if (Marked(places_.local) && !Marked(places_.unreliable)) return {};
  return [this, &obs](int n) { return Spread(n, obs); };
}

// Beyond the paper: people only shorten ranges, so on an exact map an estimate that many beams
// read through is wrong however unique it looks.
bool DiscreteStatusLocalizer::ReadThrough(const LaserScan& informative,
                                          const std::vector<double>& ref) const {
  const double bar = params_.ambiguity.max_long_percent;
  return bar < 100.0 &&
         LongerPercent(informative, ref, params_.thresholds.range_error_fraction) > bar;
}

const GlobalScanMatcher& DiscreteStatusLocalizer::Matcher() {
  if (!matcher_) matcher_ = std::make_unique<GlobalScanMatcher>(map_, params_.ambiguity.match);
  return *matcher_;
}

// Beyond the paper: the position was published on the last scan, and the scan disagrees with
// the dead-reckoning pose (that position moved by the odometry) in more beams than the
// re-registration level allows. The best match in a window around that pose, when its
// reliability beats the pose's by the gain, carries the samples and the dead-reckoning pose with
// it before the update: odometry that slipped or froze does not feed the corruption ratio, and
// the update scores a cloud that covers the robot.
std::optional<double> DiscreteStatusLocalizer::ReRegister(const LaserScan& scan, const Pose2& moved,
                                                          const std::vector<double>& at_from) {
  const ReRegistrationParams& r = params_.re_registration;
  if (!r.enabled || !params_.status_switching) return std::nullopt;
  const Pose2 from = *dead_reckoning_;
  const std::optional<Pose2> match = WindowMatch(
      Matcher(), ScanPointsInBase(scan, params_.laser_in_base, params_.ambiguity.match.max_points),
      from, r);
  if (!match) return std::nullopt;
  const double fraction = params_.thresholds.range_error_fraction;
  const std::vector<double> at_match = ReferenceRanges(*match, scan);
  const LaserScan seen_from = InformativeBeams(scan, at_from);
  const LaserScan seen_match = InformativeBeams(scan, at_match);
  const MatchEvidence evidence{
      ReliabilityPercent(seen_match, at_match, fraction),
      ReliabilityPercent(seen_from, at_from, fraction),
      Distance(*match, from),
      Still(moved),
      CorruptionPercent(seen_from, at_from, fraction) > params_.thresholds.corruption_percent,
      scans_since_fault_ <= r.fault_scans};
  if (!Supersedes(evidence, r)) {
    return std::nullopt;
  }
  CarrySamples(from, *match);
  filter_.ForgetRecentScores();  // the recent scores were of a cloud off the robot
  dead_reckoning_ = *match;
  scans_since_fault_ = 0;
  return CorruptionPercent(seen_match, at_match, fraction);
}

// Beyond the paper: a converged estimate that has not been published yet counts as local only
// once its own match has beaten the best match elsewhere on the map in `confirmations` checks in
// a row, by margins summing to `evidence`. Checked on scans with a filter update (the last
// answer holds in between); when a rival explains the scan better than the estimate, half of the
// samples move to it, so the filter weighs both places with the scans that follow.
bool DiscreteStatusLocalizer::UniqueEstimate(const LaserScan& scan, const Pose2& estimate,
                                             bool updated, LocalizerStep& step) {
  if (checked_ && !updated) return Confirmable();
  const AmbiguityParams& a = params_.ambiguity;
  const AmbiguityVerdict v = CheckAmbiguity(
      Matcher(), ScanPointsInBase(scan, params_.laser_in_base, a.match.max_points), estimate, a);
  step.rival_ratio = v.RivalRatio();
  if (v.rival && (!v.own || v.rival->score > v.own->score)) {
    filter_.SetSamples(WithHalfAtRival(filter_.samples(), v.rival->pose, a, rival_rng_));
    updated_at_odometry_.reset();
  }
  checked_ = true;
  const double margin = v.Margin(a.rival_floor);
  unique_streak_ = margin > 0.0 ? unique_streak_ + 1 : 0;
  evidence_ = margin > 0.0 ? evidence_ + margin : 0.0;
  return Confirmable();
}

}  // namespace dsloc
