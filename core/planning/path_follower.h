// Path tracking (behaviour P12): pure pursuit for differential drive, a pursuit velocity vector
// for holonomic robots, slowing near the goal. Source: Coulter, "Implementation of the Pure
// Pursuit Path Tracking Algorithm" (CMU-RI-TR-92-01).
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/common/twist.h"

namespace dsloc {

struct FollowerParams {
  double lookahead = 0.8;       // m
  double max_speed = 0.6;       // m/s
  double max_turn = 1.0;        // rad/s
  double goal_tolerance = 0.3;  // m
  double slow_distance = 1.0;   // m before the goal where the speed ramps down
  double turn_in_place = 1.0;   // rad: a differential robot turns on the spot beyond this bearing
  bool holonomic = false;
};

struct FollowCommand {
  Twist twist;
  bool arrived = false;
};

// One control step towards the lookahead point of `path` (map frame) from `pose`.
FollowCommand FollowPath(const std::vector<Vec2>& path, const Pose2& pose, const FollowerParams& p);

}  // namespace dsloc
