// Pedestrians as data: walkers with waypoint routes, groups, spawners and "gather around a
// target" events (the crowd of the paper's Fig. 8). Source: dsloc scenario schema.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "sim/social_force.h"

namespace dsloc {

// From `from` to `until` (s) the walker goes to a slot on a ring around the target and stands
// there facing it; afterwards it walks to `leave_to` (if given) and disappears, or resumes its
// route.
struct GatherSpec {
  bool target_robot = true;  // the robot's true position; otherwise `point`
  Vec2 point;
  double ring_radius = 0.9;  // m from the target's centre
  double slot_angle = 0.0;   // rad, where on the ring (spread by the loader)
  double from = 0.0;
  double until = std::numeric_limits<double>::infinity();
  std::optional<Vec2> leave_to;
};

struct WalkerSpec {
  Vec2 start;
  std::vector<Vec2> route;  // waypoints, visited in order
  bool loop = true;         // after the last waypoint, start again (false: stop, or despawn)
  bool despawn_at_end = false;
  double spawn_time = 0.0;  // s
  double despawn_time = std::numeric_limits<double>::infinity();
  std::optional<double> speed;   // m/s; sampled from N(1.34, 0.26) when absent
  std::optional<double> radius;  // m; sampled from U(0.25, 0.35) when absent
  int group = -1;                // walkers of one group keep together
  std::optional<GatherSpec> gather;
};

struct CrowdSpec {
  std::vector<WalkerSpec> walkers;  // groups and spawners are expanded into walkers on load
  SocialForceParams params;
  double mean_speed = 1.34;  // m/s (Weidmann 1993, used by Helbing & Molnar)
  double speed_sd = 0.26;
  double min_radius = 0.25, max_radius = 0.35;
  double mass = 70.0;               // kg
  double height = 1.7;              // m (a laser at any usual height sees the legs/body)
  double waypoint_tolerance = 0.4;  // m
  int force_hz = 50;  // social forces are re-evaluated at this rate (must divide the physics rate)
};

}  // namespace dsloc
