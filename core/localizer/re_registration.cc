// Re-registration of a published estimate in a window around it (wheel slip, frozen encoders).
// Source: beyond Lee & Chung (2006); Olson (2009) correlative matching in a search window.
#include "core/localizer/re_registration.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

void RequireIn(double v, double lo, double hi, const char* key) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(std::string("re_registration ") + key + ": expected a number in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(v));
  }
}

}  // namespace

void ValidateReRegistrationParams(const ReRegistrationParams& p) {
  RequireIn(p.below_reliability, 0.0, 100.0, "below_reliability");
  RequireIn(p.gain, 0.0, 100.0, "gain");
  RequireIn(p.window_xy, 0.0, 5.0, "window_xy");
  RequireIn(p.min_offset, 0.0, 5.0, "min_offset");
  if (p.after_dynamic_scans < 0 || p.after_dynamic_scans > 100000) {
    throw std::invalid_argument(
        "re_registration after_dynamic_scans: expected an integer in [0, 100000], got " +
        std::to_string(p.after_dynamic_scans));
  }
  if (p.fault_scans < 0 || p.fault_scans > 100000) {
    throw std::invalid_argument(
        "re_registration fault_scans: expected an integer in [0, 100000], got " +
        std::to_string(p.fault_scans));
  }
  RequireIn(p.window_theta, 0.0, 1.0, "window_theta");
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
