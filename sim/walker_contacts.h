// Contacts of pedestrians as rigid discs: overlaps between two walkers and between a walker and
// an obstacle are removed by moving the walkers, and the speed into the contact is cancelled.
// Source: position-based contact projection (Jakobsen 2001; Müller et al. 2007, sec. 3.3).
#pragma once

#include "core/common/pose2.h"
#include "sim/physics_world.h"

namespace dsloc {

struct WalkerDisc {
  Vec2 position;
  Vec2 velocity;
  double radius;
};

// Two walkers of equal mass that overlap are pushed apart along the line of their centres, each
// by half the overlap; a closing speed along that line is shared out (a perfectly inelastic
// contact). True if they overlapped.
bool SeparateWalkers(WalkerDisc& a, WalkerDisc& b);

// A walker overlapping an obstacle (`o` its nearest outline point, distance 0 when the centre is
// inside) is moved out along the obstacle's normal until it touches, and its speed into the
// obstacle, relative to the obstacle's own velocity, is removed. True if it overlapped.
bool PushOutOfObstacle(WalkerDisc& w, const ObstaclePoint& o, Vec2 obstacle_velocity);

}  // namespace dsloc
