// Making way: the lateral direction a holonomic robot steps to when people block its path.
// Source: the corridor test of reactive obstacle avoidance (free_space.h), applied sideways.
#include "core/planning/side_step.h"

#include <numbers>

#include "core/planning/free_space.h"

namespace dsloc {

std::optional<SideStep> ChooseSideStep(const LaserScan& scan, const Pose2& laser, double travel,
                                       double robot_radius, double min_free) {
  const double right = travel - 0.5 * std::numbers::pi;
  const double left = travel + 0.5 * std::numbers::pi;
  const SideStep r{right, FreeDistanceToward(scan, laser, right, robot_radius)};
  const SideStep l{left, FreeDistanceToward(scan, laser, left, robot_radius)};
  const SideStep best = l.free > r.free ? l : r;
  if (!(best.free > min_free)) return std::nullopt;
  return best;
}

}  // namespace dsloc
