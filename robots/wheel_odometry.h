// Wheel-encoder odometry: commanded twist -> wheel rotations -> ground motion (with systematic
// and slip errors) and -> dead-reckoned pose (nominal geometry). Source: Borenstein & Feng (1996).
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/common/random.h"
#include "robots/robot_description.h"

namespace dsloc {

// One control step of the drive: what the wheels did to the ground (the body's true twist, to be
// applied to the physics body) and the dead-reckoning pose from the encoders.
class WheelOdometry {
 public:
  WheelOdometry(const RobotDescription& robot, Rng rng, Pose2 start);

  // The motors turn the wheels at the rates the nominal model computes for `command` over dt.
  // Returns the ground twist the wheels produce with the actual (erroneous) geometry and slip.
  // The encoders count the rotation; the odometry pose integrates it with the nominal geometry.
  Twist Step(const Twist& command, double dt);

  const Pose2& pose() const { return pose_; }
  void Reset(const Pose2& pose) { pose_ = pose; }
  // Total encoder ticks per wheel so far (for traces and tests).
  const std::vector<long long>& ticks() const { return ticks_; }

 private:
  std::vector<double> WheelRates(const Twist& command, bool actual) const;
  Twist BodyFromRim(const std::vector<double>& rim_rates, bool actual) const;
  double Encode(std::size_t wheel, double angle);

  RobotDescription robot_;
  Rng rng_;
  Pose2 pose_;
  std::vector<double> nominal_radius_;
  std::vector<double> actual_radius_;
  std::vector<double> angle_total_;
  std::vector<long long> ticks_;
};

// Integrates a body-frame displacement (dx, dy, dtheta) at pose p along its mid heading.
Pose2 IntegrateMidpoint(const Pose2& p, double dx, double dy, double dtheta);

}  // namespace dsloc
