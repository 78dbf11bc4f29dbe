// Wheel odometry against the truth: exact wheels, wheel and wheelbase errors, slip, ticks, omni.
// Source: robots/wheel_odometry.h.
#include "robots/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robots/robot_yaml.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

RobotDescription DiffRobot() {
  RobotDescription r;
  r.name = "test";
  r.drive = DriveType::kDifferential;
  r.geometry.wheel_radius = 0.1;
  r.geometry.wheel_base = 0.5;
  return r;
}

// Drives `command` for `seconds` and returns the true pose (integrating the ground twist).
struct DriveResult {
  Pose2 truth;
  Pose2 odometry;
};
DriveResult Drive(WheelOdometry& odo, Pose2 truth, const Twist& command, double seconds) {
  const double dt = 0.01;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
    const Twist g = odo.Step(command, dt);
    truth = IntegrateMidpoint(truth, g.vx * dt, g.vy * dt, g.w * dt);
  }
  return {truth, odo.pose()};
}

// UMBmark-style square: 4 x (4 m straight, 90 degree turn on the spot), counter-clockwise.
DriveResult Square(const RobotDescription& r, std::uint64_t seed) {
  WheelOdometry odo(r, Rng(seed), {});
  DriveResult run{{}, {}};
  for (int side = 0; side < 4; ++side) {
    run = Drive(odo, run.truth, {0.5, 0.0, 0.0}, 8.0);
    run = Drive(odo, run.truth, {0.0, 0.0, kPi / 4}, 2.0);
  }
  return run;
}

TEST(WheelOdometry, WithoutErrorsOdometryEqualsTruth) {
  const DriveResult run = Square(DiffRobot(), 1);
  EXPECT_THAT(run.odometry, PoseNear(run.truth, 1e-9, 1e-9));
  EXPECT_THAT(run.truth, PoseNear(Pose2{0, 0, 0}, 1e-6, 1e-6));
}

TEST(WheelOdometry, UnequalWheelsCurveTheRealPathAsPredicted) {
  // Left wheel 0.5 % larger, right 0.5 % smaller: the robot veers right (clockwise) while the
  // encoders report a straight line. Over a straight run of length L the heading error is
  // (r_R - r_L) / r * L / b = -0.01 * L / b.
  RobotDescription r = DiffRobot();
  r.odometry.left_wheel_scale = 1.005;
  r.odometry.right_wheel_scale = 0.995;
  WheelOdometry odo(r, Rng(1), {});
  const DriveResult run = Drive(odo, {}, {0.5, 0.0, 0.0}, 8.0);  // L = 4 m
  EXPECT_NEAR(run.odometry.theta, 0.0, 1e-12);
  EXPECT_NEAR(run.truth.theta, -0.01 * 4.0 / 0.5, 1e-6);
  EXPECT_LT(run.truth.y, 0.0);  // veered right
  // Lateral error of a constant-curvature arc: y ~ -L^2 k / 2 with k = 0.02 rad/m.
  EXPECT_NEAR(run.truth.y, -4.0 * 4.0 * 0.02 / 2.0, 0.005);
}

TEST(WheelOdometry, WheelbaseErrorTurnsSquareCornersShort) {
  // Actual wheelbase 2 % larger than nominal: each commanded 90 degree turn really turns
  // 90 / 1.02 degrees, so the true square does not close; the error grows with every corner.
  RobotDescription r = DiffRobot();
  r.odometry.wheel_base_scale = 1.02;
  const DriveResult run = Square(r, 1);
  EXPECT_THAT(run.odometry, PoseNear(Pose2{0, 0, 0}, 1e-6, 1e-6));
  EXPECT_NEAR(run.truth.theta, NormalizeAngle(4 * (kPi / 2) / 1.02), 1e-6);
  EXPECT_GT(Distance(run.truth, run.odometry), 0.3);
}

TEST(WheelOdometry, SlipNoiseVarianceGrowsWithDistance) {
  // Ground distance of each wheel = rolled + N(0, k^2 |rolled|): after 2 m straight the true
  // forward distance has variance k^2 * 2 m / 2 (mean of two independent wheels).
  RobotDescription r = DiffRobot();
  r.odometry.slip_k = 0.01;
  const int n = 400;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    WheelOdometry odo(r, Rng::Stream(11, "slip/" + std::to_string(i)), {});
    const DriveResult run = Drive(odo, {}, {0.5, 0.0, 0.0}, 4.0);
    sum += run.truth.x;
    sum2 += run.truth.x * run.truth.x;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 2.0, 0.002);
  EXPECT_NEAR(sd, 0.01 * std::sqrt(2.0 / 2.0), 0.0015);
}

TEST(WheelOdometry, EncoderQuantizationIsBounded) {
  RobotDescription r = DiffRobot();
  r.odometry.encoder_ticks_per_rev = 1000;
  WheelOdometry odo(r, Rng(1), {});
  const DriveResult run = Drive(odo, {}, {0.3, 0.0, 0.0}, 5.0);
  // One tick is 2 pi 0.1 / 1000 = 0.63 mm of wheel travel.
  EXPECT_NEAR(run.odometry.x, run.truth.x, 0.00063);
  EXPECT_GT(odo.ticks()[0], 2380);
}

TEST(WheelOdometry, OmniPlacementErrorScalesRotation) {
  RobotDescription r;
  r.drive = DriveType::kOmni;
  r.geometry.wheel_radius = 0.08;
  r.geometry.placement_radius = 0.3;
  r.geometry.wheel_angles = {0.0, 2 * kPi / 3, 4 * kPi / 3};
  r.odometry.placement_radius_scale = 1.05;
  WheelOdometry odo(r, Rng(1), {});
  const DriveResult run = Drive(odo, {}, {0.0, 0.0, 0.5}, 2.0);
  EXPECT_NEAR(run.odometry.theta, 1.0, 1e-9);
  EXPECT_NEAR(run.truth.theta, 1.0 / 1.05, 1e-9);
  // Strafing is unaffected by the placement radius.
  WheelOdometry strafe(r, Rng(1), {});
  const DriveResult side = Drive(strafe, {}, {0.0, 0.4, 0.0}, 2.5);
  EXPECT_THAT(side.truth, PoseNear(Pose2{0.0, 1.0, 0.0}, 1e-9, 1e-9));
}

}  // namespace
}  // namespace dsloc
