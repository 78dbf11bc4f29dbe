// A simulated robot: a Box2D body moved by its drive (acceleration-limited velocity commands),
// wheel-encoder odometry and its lasers. Source: robots/ models applied to a Box2D body.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "robots/robot_description.h"
#include "robots/wheel_odometry.h"
#include "sim/lrf.h"
#include "sim/physics_world.h"

namespace dsloc {

class RobotBody {
 public:
  RobotBody(PhysicsWorld& world, const RobotDescription& robot, const Pose2& start,
            std::uint64_t seed, int id);

  const RobotDescription& description() const { return robot_; }
  // The velocity the controller asks for; reached within the acceleration limits.
  void Command(const Twist& target) { target_ = target; }
  // Applies one control step: limits, wheels, odometry, and the body's velocity for the physics.
  void BeforePhysics(double dt);

  Pose2 TruePose() const;
  const Pose2& OdometryPose() const { return odometry_.pose(); }
  const Twist& CommandedTwist() const { return current_; }
  const b2Body* body() const { return body_; }
  std::vector<Lrf>& lasers() { return lasers_; }
  const WheelOdometry& odometry() const { return odometry_; }
  // Carries the robot elsewhere (a kidnapping); the odometry does not notice.
  void Teleport(const Pose2& pose);

 private:
  RobotDescription robot_;
  b2Body* body_;
  WheelOdometry odometry_;
  std::vector<Lrf> lasers_;
  Twist target_;
  Twist current_;
};

}  // namespace dsloc
