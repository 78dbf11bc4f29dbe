// Random motion with obstacle avoidance from the scan alone.
// Source: wander behaviour; Lee & Chung (2006) P13.
#include "core/planning/random_explorer.h"

#include <algorithm>
#include <cmath>

#include "core/planning/free_space.h"

namespace dsloc {

double RandomExplorer::OpenBearing(const LaserScan& scan, const Pose2& laser) const {
  // The beam whose +-10 degree neighbourhood has the largest minimum range.
  const int half =
      std::max(1, static_cast<int>(std::round(0.17 / std::max(scan.angle_increment, 1e-3))));
  double best = -1.0, bearing = 0.0;
  const int n = static_cast<int>(scan.ranges.size());
  for (int i = 0; i < n; ++i) {
    double m = 1e9;
    for (int k = std::max(0, i - half); k <= std::min(n - 1, i + half); ++k) {
      const double r = std::isfinite(scan.ranges[static_cast<std::size_t>(k)])
                           ? scan.ranges[static_cast<std::size_t>(k)]
                           : scan.range_max;
      m = std::min(m, r);
    }
    if (m > best) {
      best = m;
      bearing = laser.theta + scan.BeamAngle(static_cast<std::size_t>(i));
    }
  }
  return NormalizeAngle(bearing);
}

namespace {
constexpr double kMinTurn = 0.3;  // rad: the smallest turn away from an obstacle
}  // namespace

Twist RandomExplorer::Command(const LaserScan& scan, const Pose2& laser, double now) {
  const double free = FreeDistanceAhead(scan, laser, p_.robot_radius);
  if (mode_until_ < 0.0) mode_until_ = now + p_.mean_leg_time * rng_.Uniform(0.5, 1.5);
  if (mode_ == Mode::kForward && (free < p_.stop_distance || now >= mode_until_)) {
    // Blocked: turn towards open space; leg over: turn by a random angle.
    double bearing = free < p_.stop_distance
                         ? OpenBearing(scan, laser)
                         : rng_.Uniform(-p_.max_random_turn, p_.max_random_turn);
    if (std::abs(bearing) < kMinTurn) bearing = std::copysign(kMinTurn, bearing);
    turn_rate_ = bearing >= 0.0 ? p_.turn_speed : -p_.turn_speed;
    mode_ = Mode::kTurn;
    mode_until_ = now + std::abs(bearing) / p_.turn_speed;
  } else if (mode_ == Mode::kTurn && now >= mode_until_) {
    if (free < p_.stop_distance) {
      mode_until_ = now + kMinTurn / p_.turn_speed;  // still blocked: keep turning the same way
    } else {
      mode_ = Mode::kForward;
      mode_until_ = now + p_.mean_leg_time * rng_.Uniform(0.5, 1.5);
    }
  }
  if (mode_ == Mode::kTurn) return {0.0, 0.0, turn_rate_};
  const double speed = p_.speed * std::clamp((free - p_.stop_distance) / 1.0, 0.3, 1.0);
  return {speed, 0.0, 0.0};
}

}  // namespace dsloc
