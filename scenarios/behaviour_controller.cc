// Behaviours P12 (planned path tracking) and P13 (random motion) as velocity commands.
// Source: Lee & Chung (2006) Sec. III-C; core/planning.
#include "scenarios/behaviour_controller.h"

#include <algorithm>
#include <cmath>

#include "core/planning/free_space.h"
#include "core/planning/side_step.h"

namespace dsloc {
namespace {

// Making way (holonomic robots): after this long stopped before people, step aside for this
// long, at most this fast.
constexpr double kYieldAfter = 1.5;  // s
constexpr double kYieldFor = 3.0;    // s
constexpr double kYieldSpeed = 0.3;  // m/s
constexpr double kYieldProbe = 0.1;  // m: stop when this far on leaves the planner's free space

// Speed factor for `free` metres ahead: full beyond 0.65 m, stop at 0.05 m.
double SlowDown(double free) { return std::clamp((free - 0.05) / 0.6, 0.0, 1.0); }

}  // namespace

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

void BehaviourController::ForgetYield() {
  blocked_since_.reset();
  yield_until_ = -1e9;
}

Twist BehaviourController::StepAside(const LaserScan& scan, const Pose2& laser,
                                     const Pose2& pose) const {
  // Not out of the planner's free space: a robot turning back to its path beside a wall would
  // scrape it, and the scrape would turn the robot unseen by its odometry.
  const double world = pose.theta + yield_direction_;
  const Vec2 ahead = pose.Translation() + kYieldProbe * Vec2{std::cos(world), std::sin(world)};
  if (!planner_.Traversable(ahead)) return {};
  const double scale = SlowDown(FreeDistanceToward(scan, laser, yield_direction_, robot_radius_));
  const double v = std::min(kYieldSpeed, follower_.max_speed) * scale;
  return {v * std::cos(yield_direction_), v * std::sin(yield_direction_), 0.0};
}

Twist BehaviourController::Command(const LocalizerStep& step, const LaserScan& scan,
                                   const Pose2& laser, double now) {
  if (step.behaviour == Behaviour::kRandomMotion || !step.position) {
    path_.clear();
    ForgetYield();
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
    ForgetYield();
    ++goal_index_;
    ++goals_reached_;
    if (goal_index_ >= spec_.goals.size()) {
      goal_index_ = 0;
      goals_done_ = !spec_.loop_goals;
    }
    return {};
  }
  if (now < yield_until_) return StepAside(scan, laser, pose);
  // People in the way: slow down and stop before touching them, looking along the direction of
  // travel (sideways for a holonomic robot that strafes).
  Twist t = c.twist;
  const double direction = std::atan2(t.vy, t.vx);
  // The corridor is exactly the robot's width (no margin), so a door the planner fits the robot
  // through does not read as blocked; the planner keeps the clearance from walls.
  const double scale = SlowDown(FreeDistanceToward(scan, laser, direction, robot_radius_));
  if (scale > 0.0) {
    blocked_since_.reset();
  } else if (!blocked_since_) {
    blocked_since_ = now;
  }
  // Stopped before people for a while: a holonomic robot steps aside to let them pass (waiting
  // alone deadlocks a corridor: they press towards the robot, it waits for them).
  if (follower_.holonomic && blocked_since_ && now - *blocked_since_ >= kYieldAfter) {
    if (const std::optional<SideStep> side =
            ChooseSideStep(scan, laser, direction, robot_radius_, 0.1)) {
      yield_direction_ = side->direction;
      yield_until_ = now + kYieldFor;
      blocked_since_.reset();
      return StepAside(scan, laser, pose);
    }
  }
  t.vx *= scale;
  t.vy *= scale;
  return t;
}

}  // namespace dsloc
