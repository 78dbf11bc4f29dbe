// The path follower brings diff-drive and holonomic robots to the goal, turns in place when behind.
// Source: core/planning/path_follower.h.
#include "core/planning/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// Integrates the follower's commands with ideal kinematics.
Pose2 Track(const std::vector<Vec2>& path, Pose2 pose, const FollowerParams& p, double seconds,
            bool* arrived) {
  const double dt = 0.05;
  *arrived = false;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    const FollowCommand c = FollowPath(path, pose, p);
    if (c.arrived) {
      *arrived = true;
      break;
    }
    const double th = pose.theta + c.twist.w * dt / 2;
    pose = {pose.x + (std::cos(th) * c.twist.vx - std::sin(th) * c.twist.vy) * dt,
            pose.y + (std::sin(th) * c.twist.vx + std::cos(th) * c.twist.vy) * dt,
            NormalizeAngle(pose.theta + c.twist.w * dt)};
  }
  return pose;
}

TEST(PathFollower, DifferentialRobotReachesTheGoalOfAnLPath) {
  FollowerParams p;
  bool arrived = false;
  const Pose2 end = Track({{0, 0}, {4, 0}, {4, 3}}, {0, 0, std::numbers::pi}, p, 60, &arrived);
  EXPECT_TRUE(arrived);
  EXPECT_THAT(end.Translation(), VecNear(Vec2{4, 3}, p.goal_tolerance + 0.02));
}

TEST(PathFollower, HolonomicRobotReachesTheGoal) {
  FollowerParams p;
  p.holonomic = true;
  bool arrived = false;
  const Pose2 end = Track({{0, 0}, {0, 3}, {-2, 3}}, {0, 0, 0}, p, 60, &arrived);
  EXPECT_TRUE(arrived);
  EXPECT_THAT(end.Translation(), VecNear(Vec2{-2, 3}, p.goal_tolerance + 0.02));
}

TEST(PathFollower, DifferentialTurnsInPlaceWhenTheTargetIsBehind) {
  const FollowCommand c = FollowPath({{0, 0}, {-3, 0}}, {0, 0, 0}, FollowerParams{});
  EXPECT_EQ(c.twist.vx, 0.0);
  EXPECT_NE(c.twist.w, 0.0);
  EXPECT_EQ(c.twist.vy, 0.0);
}

TEST(PathFollower, EmptyPathMeansArrived) {
  EXPECT_TRUE(FollowPath({}, {}, FollowerParams{}).arrived);
}

}  // namespace
}  // namespace dsloc
