// Turns the net's behaviour (P12 planned path tracking, P13 random motion) into velocity commands:
// A* to the goals from the published position, pure pursuit along the path, a scan-only wander.
// Source: Lee & Chung (2006) Sec. III-C; core/planning (A*, pure pursuit, random explorer).
#pragma once

#include <optional>
#include <vector>

#include "core/localizer/discrete_status_localizer.h"
#include "core/planning/grid_planner.h"
#include "core/planning/path_follower.h"
#include "core/planning/random_explorer.h"
#include "robots/robot_description.h"
#include "scenarios/run_scenario.h"

namespace dsloc {

class BehaviourController {
 public:
  BehaviourController(const OccupancyGrid& map, const RobotDescription& robot,
                      const BehaviourSpec& spec, std::uint64_t seed);
  // The command after a localizer update at time `now`.
  Twist Command(const LocalizerStep& step, const LaserScan& scan, const Pose2& laser, double now);
  const std::vector<Vec2>& path() const { return path_; }
  // A goal the robot can stand at (inside the map, clear of obstacles by its radius).
  bool Reachable(Vec2 goal) const { return planner_.Traversable(goal); }
  std::optional<Vec2> goal() const;
  // Goals reached so far (each arrival counts, also when the goals loop).
  int goals_reached() const { return goals_reached_; }

 private:
  // The command while making way: sideways in yield_direction_, slowing before what the scan sees.
  Twist StepAside(const LaserScan& scan, const Pose2& laser, const Pose2& pose) const;
  // No longer stopped or stepping aside (a new goal, or no path tracking).
  void ForgetYield();

  GridPlanner planner_;
  RandomExplorer explorer_;
  FollowerParams follower_;
  BehaviourSpec spec_;
  double robot_radius_;
  std::size_t goal_index_ = 0;
  bool goals_done_ = false;
  int goals_reached_ = 0;
  std::vector<Vec2> path_;
  double planned_at_ = -1e9;
  std::optional<double> blocked_since_;  // stopped before something the scan sees since then
  double yield_until_ = -1e9;            // stepping aside until then
  double yield_direction_ = 0.0;         // rad in base_link
};

}  // namespace dsloc
