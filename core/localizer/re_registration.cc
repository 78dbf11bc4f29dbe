// Re-registration of a published estimate in a window around it (wheel slip, frozen encoders).
// Source: beyond Lee & Chung (2006); Olson (2009) correlative matching in a search window.
#include "core/localizer/re_registration.h"

#include <cmath>

#include "core/common/range_check.h"

namespace dsloc {

void ValidateReRegistrationParams(const ReRegistrationParams& p) {
  RequireNumberIn(p.below_reliability, 0.0, 100.0, "re_registration below_reliability");
  RequireNumberIn(p.gain, 0.0, 100.0, "re_registration gain");
  RequireNumberIn(p.window_xy, 0.0, 5.0, "re_registration window_xy");
  RequireNumberIn(p.min_offset, 0.0, 5.0, "re_registration min_offset");
  RequireIntegerIn(p.after_dynamic_scans, 0, 100000, "re_registration after_dynamic_scans");
  RequireIntegerIn(p.fault_scans, 0, 100000, "re_registration fault_scans");
  RequireNumberIn(p.window_theta, 0.0, 1.0, "re_registration window_theta");
  RequireNumberIn(p.max_blind_m, 0.0, 1000.0, "re_registration max_blind_m");
}

bool Still(const Pose2& moved) {
  return moved.Translation().Norm() < 1e-3 && std::abs(moved.theta) < 1e-3;
}

std::optional<Pose2> WindowMatch(const GlobalScanMatcher& matcher, const std::vector<Vec2>& points,
                                 const Pose2& estimate, const ReRegistrationParams& p) {
  const std::optional<MatchCandidate> m =
      matcher.Best(points, 0.0, {estimate, p.window_xy, p.window_theta});
  if (!m) return std::nullopt;
  return m->pose;
}

bool Supersedes(const MatchEvidence& e, const ReRegistrationParams& p) {
  return e.match_reliability >= e.estimate_reliability + p.gain &&
         (e.still || e.offset >= p.min_offset || (e.dynamic_at_estimate && e.recent_fault));
}

SampleSet Carried(SampleSet samples, const Pose2& from, const Pose2& to) {
  const Pose2 motion = to * from.Inverse();  // map frame: motion * from == to
  for (Sample& s : samples) s.pose = motion * s.pose;
  return samples;
}

}  // namespace dsloc
