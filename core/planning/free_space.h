// How far a robot can drive straight ahead before touching what its scan sees.
// Source: the corridor test of simple reactive obstacle avoidance.
#pragma once

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"

namespace dsloc {

// Metres between the robot's front (radius) and the nearest scan point inside the corridor of
// width 2 (radius + margin) straight ahead; 1e9 when the corridor is empty. `laser` is the
// laser's pose in base_link.
double FreeDistanceAhead(const LaserScan& scan, const Pose2& laser, double robot_radius,
                         double margin = 0.1);

// The same towards `direction` (rad in base_link) in a corridor exactly the robot's width.
double FreeDistanceToward(const LaserScan& scan, const Pose2& laser, double direction,
                          double robot_radius);

}  // namespace dsloc
