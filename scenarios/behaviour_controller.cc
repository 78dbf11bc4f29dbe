// Behaviours P12 (planned path tracking) and P13 (random motion) as velocity commands.
// Source: Lee & Chung (2006) Sec. III-C; core/planning.
#include "scenarios/behaviour_controller.h"

#include <algorithm>
#include <cmath>

#include "core/planning/free_space.h"

namespace dsloc {

BehaviourController::BehaviourController(const OccupancyGrid& map, const RobotDescription& robot,
                                         const BehaviourSpec& spec, std::uint64_t seed)
    : planner_(map, {robot.radius + 0.05, 0.4, 3.0}),
      explorer_({spec.explore_speed, std::min(0.8, robot.limits.max_angular), robot.radius, 0.6,
                 8.0, 1.6},
                Rng::Stream(seed, "behaviour/explorer")),
      spec_(spec),
      robot_radius_(robot.radius) {
  follower_.max_speed = std::min(spec.speed, robot.limits.max_linear);
  follower_.max_turn = robot.limits.max_angular;
  follower_.holonomic = robot.drive == DriveType::kOmni;
  // A short lookahead keeps the robot on the planned line through doors instead of cutting
  // their corners.
  follower_.lookahead = 0.4;
}

std::optional<Vec2> BehaviourController::goal() const {
  if (goals_done_ || spec_.goals.empty()) return std::nullopt;
  return spec_.goals[goal_index_];
}

Twist BehaviourController::Command(const LocalizerStep& step, const LaserScan& scan,
                                   const Pose2& laser, double now) {
  if (step.behaviour == Behaviour::kRandomMotion || !step.position) {
    path_.clear();
    return explorer_.Command(scan, laser, now);
  }
  const std::optional<Vec2> g = goal();
  if (!g) return {};  // P12 without goals: stand still (e.g. a guide robot waiting)
  const Pose2 pose = *step.position;
  // Replan every 2 s (people move, the estimate moves) or when there is no path.
  if (path_.empty() || now - planned_at_ > 2.0) {
    path_ = planner_.Plan(pose.Translation(), *g);
    planned_at_ = now;
  }
  if (path_.empty()) return {0.0, 0.0, 0.3};  // no path from here: turn and try again
  const FollowCommand c = FollowPath(path_, pose, follower_);
  if (c.arrived) {
    path_.clear();
    ++goal_index_;
    ++goals_reached_;
    if (goal_index_ >= spec_.goals.size()) {
      goal_index_ = 0;
      goals_done_ = !spec_.loop_goals;
    }
    return {};
  }
  // People in the way: slow down and stop before touching them, looking along the direction of
  // travel (sideways for a holonomic robot that strafes).
  Twist t = c.twist;
  const double direction = std::atan2(t.vy, t.vx);
  const Pose2 laser_along_travel = Pose2{0.0, 0.0, -direction} * laser;
  // The corridor is exactly the robot's width (no margin), so a door the planner fits the robot
  // through does not read as blocked; the planner keeps the clearance from walls.
  const double free = FreeDistanceAhead(scan, laser_along_travel, robot_radius_, 0.0);
  const double scale = std::clamp((free - 0.05) / 0.6, 0.0, 1.0);
  t.vx *= scale;
  t.vy *= scale;
  return t;
}

}  // namespace dsloc
