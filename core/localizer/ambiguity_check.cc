// Whether a converged estimate is the only place that explains the scan (own match vs rival).
// Source: beyond Lee & Chung (2006); Hess et al. (2016) branch-and-bound global search.
#include "core/localizer/ambiguity_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

void RequireIn(double v, double lo, double hi, const char* key) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(std::string("ambiguity ") + key + ": expected a number in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(v));
  }
}

}  // namespace

void ValidateAmbiguityParams(const AmbiguityParams& p) {
  RequireIn(p.rival_floor, 0.0, 1.0, "rival_floor");
  RequireIn(p.evidence, 0.0, 1000.0, "evidence");
  RequireIn(p.radius, 0.0, 100.0, "radius");
  RequireIn(p.angle, 0.0, 3.1416, "angle");
  RequireIn(p.agree_xy, 0.0, 100.0, "agree_xy");
  RequireIn(p.agree_theta, 0.0, 3.1416, "agree_theta");
  if (p.confirmations < 1 || p.confirmations > 1000) {
    throw std::invalid_argument("ambiguity confirmations: expected an integer in [1, 1000], got " +
                                std::to_string(p.confirmations));
  }
  ValidateGlobalMatchParams(p.match);
}

double AmbiguityVerdict::RivalRatio() const {
  if (!rival || !own || own->score <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return rival->score / own->score;
}

double AmbiguityVerdict::Margin(double rival_floor) const {
  if (!own || !agrees) return 0.0;
  return 1.0 - (rival ? std::max(RivalRatio(), rival_floor) : rival_floor);
}

AmbiguityVerdict CheckAmbiguity(const GlobalScanMatcher& matcher, const std::vector<Vec2>& points,
                                const Pose2& estimate, const AmbiguityParams& p) {
  AmbiguityVerdict v;
  v.own = matcher.Best(points, 0.0, {estimate, p.radius, p.angle});
  const double own_score = v.own ? v.own->score : 0.0;
  v.rival = matcher.Best(points, p.rival_floor * own_score, {},
                         MatchExclusion{estimate, p.radius, p.angle});
  v.agrees = v.own && Distance(v.own->pose, estimate) <= p.agree_xy &&
             AngleDistance(v.own->pose.theta, estimate.theta) <= p.agree_theta;
  return v;
}

SampleSet WithHalfAtRival(SampleSet samples, const Pose2& rival, const AmbiguityParams& p,
                          Rng& rng) {
  const double w = 1.0 / static_cast<double>(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].weight = w;
    if (i % 2 == 1) {
      const double x = rival.x + 0.5 * p.agree_xy * rng.Normal();
      const double y = rival.y + 0.5 * p.agree_xy * rng.Normal();
      samples[i].pose = {x, y, NormalizeAngle(rival.theta + 0.5 * p.agree_theta * rng.Normal())};
    }
  }
  return samples;
}

}  // namespace dsloc
