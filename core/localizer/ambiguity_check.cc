// Whether a converged estimate is the only place that explains the scan (own match vs rival).
// Source: beyond Lee & Chung (2006); Hess et al. (2016) branch-and-bound global search.
#include "core/localizer/ambiguity_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/range_check.h"

namespace dsloc {

void ValidateAmbiguityParams(const AmbiguityParams& p) {
  RequireNumberIn(p.rival_floor, 0.0, 1.0, "ambiguity rival_floor");
  RequireNumberIn(p.evidence, 0.0, 1000.0, "ambiguity evidence");
  RequireNumberIn(p.radius, 0.0, 100.0, "ambiguity radius");
  RequireNumberIn(p.angle, 0.0, 3.1416, "ambiguity angle");
  RequireNumberIn(p.agree_xy, 0.0, 100.0, "ambiguity agree_xy");
  RequireNumberIn(p.agree_theta, 0.0, 3.1416, "ambiguity agree_theta");
  RequireIntegerIn(p.confirmations, 1, 1000, "ambiguity confirmations");
  RequireNumberIn(p.max_long_percent, 0.0, 100.0, "ambiguity max_long_percent");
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
