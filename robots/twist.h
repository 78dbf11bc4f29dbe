// Drive velocity limits and acceleration-limited tracking of a commanded twist.
// Source: simple slew-rate limiting as in ROS velocity smoothers.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/common/twist.h"

namespace dsloc {

struct VelocityLimits {
  double max_linear = 1.0;         // m/s, norm of (vx, vy)
  double max_angular = 1.0;        // rad/s
  double max_linear_accel = 1.0;   // m/s^2
  double max_angular_accel = 2.0;  // rad/s^2
};

// Moves `current` towards `target` by at most one step of the acceleration limits over dt,
// after capping the target at the speed limits. The linear part keeps its direction.
inline Twist LimitTwist(const Twist& current, const Twist& target, const VelocityLimits& lim,
                        double dt) {
  Twist t = target;
  const double speed = std::hypot(t.vx, t.vy);
  if (speed > lim.max_linear) {
    t.vx *= lim.max_linear / speed;
    t.vy *= lim.max_linear / speed;
  }
  t.w = std::clamp(t.w, -lim.max_angular, lim.max_angular);
  const double dvx = t.vx - current.vx, dvy = t.vy - current.vy;
  const double dv = std::hypot(dvx, dvy);
  const double max_dv = lim.max_linear_accel * dt;
  Twist out = t;
  if (dv > max_dv) {
    out.vx = current.vx + dvx * max_dv / dv;
    out.vy = current.vy + dvy * max_dv / dv;
  }
  const double max_dw = lim.max_angular_accel * dt;
  out.w = current.w + std::clamp(t.w - current.w, -max_dw, max_dw);
  return out;
}

}  // namespace dsloc
