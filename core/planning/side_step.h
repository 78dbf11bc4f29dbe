// Making way: the lateral direction a holonomic robot steps to when people block its path.
// Source: the corridor test of reactive obstacle avoidance (free_space.h), applied sideways.
#pragma once

#include <optional>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"

namespace dsloc {

struct SideStep {
  double direction = 0.0;  // rad in base_link, travel direction +- pi/2
  double free = 0.0;       // m the robot can move that way before touching what the scan sees
};

// Of the two directions square to `travel` (rad in base_link), the one with more free distance
// in the scan (a corridor of the robot's width, no margin); none when neither has more than
// `min_free` metres. A tie steps to the right of travel (people keep right).
std::optional<SideStep> ChooseSideStep(const LaserScan& scan, const Pose2& laser, double travel,
                                       double robot_radius, double min_free);

}  // namespace dsloc
