// How far a robot can drive straight ahead before touching what its scan sees.
// Source: corridor test of reactive obstacle avoidance.
#include "core/planning/free_space.h"

#include <algorithm>
#include <cmath>

namespace dsloc {

double FreeDistanceAhead(const LaserScan& scan, const Pose2& laser, double robot_radius,
                         double margin) {
  double free = 1e9;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double a = laser.theta + scan.BeamAngle(i);
    const Vec2 hit = laser.Translation() + scan.ranges[i] * Vec2{std::cos(a), std::sin(a)};
    if (hit.x > 0.0 && std::abs(hit.y) < robot_radius + margin) {
      free = std::min(free, hit.x - robot_radius);
    }
  }
  return free;
}

double FreeDistanceToward(const LaserScan& scan, const Pose2& laser, double direction,
                          double robot_radius) {
  return FreeDistanceAhead(scan, Pose2{0.0, 0.0, -direction} * laser, robot_radius, 0.0);
}

}  // namespace dsloc
