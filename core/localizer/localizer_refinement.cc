// The localizer's refinement of a pose on the map's distance field, and the rigid carry of the
// samples onto a better pose. Source: core/localizer/estimate_refinement.h; core/LOCALIZER.md.
#include <cmath>
#include <optional>
#include <vector>

#include "core/localizer/discrete_status_localizer.h"
#include "core/localizer/re_registration.h"
#include "core/matching/global_scan_matcher.h"
#include "core/status/status_measures.h"

namespace dsloc {

void DiscreteStatusLocalizer::CarrySamples(const Pose2& from, const Pose2& to) {
  const Pose2 motion = to * from.Inverse();
  const std::optional<Pose2> best = filter_.best();
  filter_.SetSamples(Carried(filter_.samples(), from, to),
                     best ? std::optional<Pose2>(motion * *best) : std::nullopt);
}

std::optional<DiscreteStatusLocalizer::Refinement> DiscreteStatusLocalizer::Refined(
    const LaserScan& scan, const Pose2& pose) const {
  if (!refiner_) return std::nullopt;
  return RangesAt(scan, refiner_->Refine(ScanPointsInBase(scan, params_.laser_in_base,
                                                          static_cast<int>(scan.ranges.size())),
                                         pose));
}

DiscreteStatusLocalizer::Refinement DiscreteStatusLocalizer::RangesAt(const LaserScan& scan,
                                                                      const Pose2& pose) const {
  Refinement r{pose, ReferenceRanges(pose, scan), {}};
  r.informative = InformativeBeams(scan, r.ranges);
  return r;
}

DiscreteStatusLocalizer::Refinement DiscreteStatusLocalizer::RefineEstimate(
    const LaserScan& scan, Refinement estimate, const std::optional<Refinement>& prediction) {
  const double fraction = params_.thresholds.range_error_fraction;
  const auto reliability = [fraction](const Refinement& r) {
    return ReliabilityPercent(r.informative, r.ranges, fraction);
  };
  // The estimate's match when it is more reliable; the samples move only if it is published.
  std::optional<Refinement> matched = Refined(scan, estimate.pose);
  if (matched && !(reliability(*matched) > reliability(estimate))) matched.reset();
  const Refinement& candidate = matched ? *matched : estimate;
  // A mode the refinement could not have reached from the prediction (the correlative window,
  // map axes) is a jump: the prediction stands when it is at least as reliable, and the samples
  // stay, so the mode wins once the scans support it better.
  if (prediction) {
    const EstimateRefinementParams& p = params_.refinement;
    const bool jumped =
        std::abs(candidate.pose.x - prediction->pose.x) > p.window_xy ||
        std::abs(candidate.pose.y - prediction->pose.y) > p.window_xy ||
        AngleDistance(candidate.pose.theta, prediction->pose.theta) > p.window_theta;
    if (jumped && reliability(*prediction) >= reliability(candidate)) return *prediction;
  }
  if (!matched) return estimate;
  CarrySamples(estimate.pose, matched->pose);
  return std::move(*matched);
}

}  // namespace dsloc
