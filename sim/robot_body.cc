// A simulated robot: Box2D body, drive, odometry and lasers.
// Source: robots/ kinematics; Box2D velocity control (SetLinearVelocity each step).
#include "sim/robot_body.h"

#include <cmath>
#include <string>

namespace dsloc {

RobotBody::RobotBody(PhysicsWorld& world, const RobotDescription& robot, const Pose2& start,
                     std::uint64_t seed, int id)
    : robot_(robot),
      body_(robot.footprint.empty()
                ? world.CreateCircleBody(start.Translation(), robot.radius, robot.mass,
                                         {BodyKind::kRobot, id, robot.height})
                : world.CreatePolygonBody(start, robot.footprint, robot.mass,
                                          {BodyKind::kRobot, id, robot.height})),
      odometry_(robot, Rng::Stream(seed, "robot/" + std::to_string(id) + "/odometry"), start) {
  body_->SetTransform(body_->GetPosition(), static_cast<float>(start.theta));
  body_->SetBullet(true);
  for (std::size_t i = 0; i < robot.lasers.size(); ++i) {
    lasers_.emplace_back(robot.lasers[i], Rng::Stream(seed, "robot/" + std::to_string(id) +
                                                                "/laser/" + robot.lasers[i].name));
  }
}

void RobotBody::BeforePhysics(double dt) {
  Twist target = target_;
  if (robot_.drive == DriveType::kDifferential) target.vy = 0.0;
  current_ = LimitTwist(current_, target, robot_.limits, dt);
  const Twist ground = odometry_.Step(current_, dt);
  // Box2D integrates x += v dt with this velocity: taking the heading at mid-step makes that
  // Euler step the midpoint rule the odometry uses, so exact wheels give exact odometry.
  const double th = body_->GetAngle() + ground.w * dt / 2.0;
  const double c = std::cos(th), s = std::sin(th);
  body_->SetLinearVelocity(b2Vec2(static_cast<float>(c * ground.vx - s * ground.vy),
                                  static_cast<float>(s * ground.vx + c * ground.vy)));
  body_->SetAngularVelocity(static_cast<float>(ground.w));
}

Pose2 RobotBody::TruePose() const {
  const b2Vec2 p = body_->GetPosition();
  return {p.x, p.y, NormalizeAngle(body_->GetAngle())};
}

void RobotBody::Teleport(const Pose2& pose) {
  body_->SetTransform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                      static_cast<float>(pose.theta));
  body_->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body_->SetAngularVelocity(0.0f);
}

}  // namespace dsloc
