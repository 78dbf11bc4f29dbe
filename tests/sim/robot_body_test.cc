// Simulated robot bodies: acceleration-limited drive, arcs, stops at walls, strafing, laser phases.
// Source: sim/robot_body.h, sim/simulation.h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robots/robot_yaml.h"
#include "sim/simulation.h"
#include "tests/sim/test_worlds.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

SimConfig Config(const std::string& robot, Pose2 start) {
  SimConfig c;
  c.world = testing_worlds::Room();
  c.robot = LoadRobot(std::string(DSLOC_SOURCE_DIR "/robots/") + robot + ".yaml");
  c.robot.odometry = {};  // exact wheels
  if (c.robot.drive == DriveType::kOmni) {
    c.robot.odometry.wheel_scales.assign(c.robot.geometry.wheel_angles.size(), 1.0);
  }
  c.start = start;
  c.seed = 3;
  return c;
}

void RunFor(Simulation& sim, const Twist& cmd, double seconds) {
  sim.Command(cmd);
  const auto ticks = std::llround(seconds * sim.physics_hz());
  for (long long i = 0; i < ticks; ++i) sim.Step();
}

TEST(RobotBody, DiffDriveFollowsAccelerationLimitedProfile) {
  Simulation sim(Config("jinny", {2.0, 5.0, 0.0}));
  RunFor(sim, {0.5, 0.3 /* ignored: no sideways motion */, 0.0}, 4.0);
  // Jinny accelerates at 0.6 m/s^2: 0.5 * 4 - 0.5^2 / (2 * 0.6) = 1.79 m.
  const Pose2 truth = sim.robot().TruePose();
  EXPECT_THAT(truth, PoseNear(Pose2{2.0 + 2.0 - 0.25 / 1.2, 5.0, 0.0}, 0.01, 1e-4));
  // Exact wheels and no collisions: odometry equals truth up to Box2D's float precision.
  EXPECT_THAT(sim.robot().OdometryPose(), PoseNear(truth, 1e-4, 1e-5));
}

TEST(RobotBody, DiffDriveArcMatchesKinematics) {
  Simulation sim(Config("jinny", {5.0, 3.0, 0.0}));
  RunFor(sim, {0.4, 0.0, 0.4}, 3.0);
  const Pose2 truth = sim.robot().TruePose();
  EXPECT_THAT(sim.robot().OdometryPose(), PoseNear(truth, 2e-4, 1e-4));
  EXPECT_GT(truth.theta, 0.9);
  EXPECT_GT(truth.y, 3.4);
}

TEST(RobotBody, StopsAtWallsWhileWheelsKeepTurning) {
  Simulation sim(Config("jinny", {5.0, 5.0, 0.0}));
  RunFor(sim, {0.8, 0.0, 0.0}, 15.0);
  const Pose2 truth = sim.robot().TruePose();
  // Inner wall face at x = 9.9, Jinny's radius 0.4: the centre stops at 9.5.
  EXPECT_NEAR(truth.x, 9.5, 0.03);
  EXPECT_LE(truth.x, 9.5 + 0.01);
  // The encoders count the spinning wheels: odometry believes it passed through the wall.
  EXPECT_GT(sim.robot().OdometryPose().x, 14.0);
}

TEST(RobotBody, OmniStrafesSidewaysKeepingItsHeading) {
  Simulation sim(Config("psr2", {5.0, 3.0, 0.0}));
  RunFor(sim, {0.0, 0.5, 0.0}, 6.0);
  const Pose2 truth = sim.robot().TruePose();
  // PSR2 accelerates at 0.6 m/s^2: 0.5 * 6 - 0.25 / 1.2 = 2.79 m to the left.
  EXPECT_THAT(truth, PoseNear(Pose2{5.0, 3.0 + 3.0 - 0.25 / 1.2, 0.0}, 0.01, 1e-4));
  EXPECT_THAT(sim.robot().OdometryPose(), PoseNear(truth, 2e-4, 1e-4));
}

TEST(RobotBody, LasersFireOnTheirPhases) {
  Simulation sim(Config("psr1", {5.0, 5.0, 0.0}));
  std::vector<std::pair<std::int64_t, int>> fired;
  for (int i = 0; i < 40; ++i) {
    for (const ScanEvent& e : sim.Step()) fired.emplace_back(e.tick, e.laser);
  }
  // Two 10 Hz lasers at 100 Hz: front on ticks 10, 20, ...; rear on 5, 15, ...
  const std::vector<std::pair<std::int64_t, int>> expected = {{5, 1},  {10, 0}, {15, 1}, {20, 0},
                                                              {25, 1}, {30, 0}, {35, 1}, {40, 0}};
  EXPECT_EQ(fired, expected);
}

}  // namespace
}  // namespace dsloc
