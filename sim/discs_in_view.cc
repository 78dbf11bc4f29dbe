// The discs one scan can see and the nearest along each beam.
// Source: Ericson (2005), Real-Time Collision Detection, sec. 5.3.2 (ray vs sphere).
#include "sim/discs_in_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dsloc {

void DiscsInView::Build(const std::vector<PedestrianDisc>& discs, const Pose2& laser, double z,
                        double max_range, double angle_min, double increment, int beams) {
  origin_ = laser.Translation();
  candidates_.clear();
  if (beams <= 0) return;
  for (const PedestrianDisc& d : discs) {
    if (!(z < d.height)) continue;
    const Vec2 m = d.centre - origin_;
    const double dist = m.Norm();
    if (dist <= d.radius || dist - d.radius > max_range) continue;  // inside it, or out of reach
    const Candidate c{d.centre, d.radius * d.radius, 0, beams - 1, d.id};
    if (increment <= 0.0) {
      candidates_.push_back(c);
      continue;
    }
    // The bearing of the centre from the first beam and the half angle the disc subtends; the
    // beam span is widened by one beam on each side against rounding.
    const double half = std::asin(d.radius / dist);
    double bearing = std::atan2(m.y, m.x) - laser.theta - angle_min;
    bearing -= 2.0 * std::numbers::pi * std::floor(bearing / (2.0 * std::numbers::pi));
    // A span across the first beam's direction wraps: look at it a turn either way too.
    for (const double b :
         {bearing - 2.0 * std::numbers::pi, bearing, bearing + 2.0 * std::numbers::pi}) {
      const double lo = std::floor((b - half) / increment) - 1.0;
      const double hi = std::ceil((b + half) / increment) + 1.0;
      if (hi < 0.0 || lo > beams - 1) continue;
      Candidate s = c;
      s.first = static_cast<int>(std::max(lo, 0.0));
      s.last = static_cast<int>(std::min(hi, static_cast<double>(beams - 1)));
      candidates_.push_back(s);
    }
  }
}

DiscHit DiscsInView::Nearest(int k, Vec2 dir) const {
  DiscHit best{std::numeric_limits<double>::infinity(), -1};
  for (const Candidate& c : candidates_) {
    if (k < c.first || k > c.last) continue;
    // |o + t dir - c|^2 = r^2 with o outside the disc: t = b - sqrt(b^2 - (|m|^2 - r^2)).
    const Vec2 m = c.centre - origin_;
    const double b = Dot(m, dir);
    if (b <= 0.0) continue;
    const double disc = b * b - (Dot(m, m) - c.radius2);
    if (disc < 0.0) continue;
    const double t = b - std::sqrt(disc);
    if (t < best.range || (t == best.range && c.id < best.id)) best = {t, c.id};
  }
  return best;
}

}  // namespace dsloc
