// Differential-drive kinematics: body twist <-> wheel angular rates, for given wheel geometry.
// Source: Siegwart & Nourbakhsh, Autonomous Mobile Robots, ch. 3; UMBmark (Borenstein & Feng 1996).
#pragma once

#include "robots/twist.h"

namespace dsloc {

struct DiffDriveGeometry {
  double left_radius;   // m
  double right_radius;  // m
  double wheel_base;    // m
};

struct WheelRates2 {
  double left;   // rad/s
  double right;  // rad/s
};

// v = (r_R w_R + r_L w_L) / 2,  w = (r_R w_R - r_L w_L) / b.
inline Twist DiffForward(const DiffDriveGeometry& g, const WheelRates2& u) {
  const double sr = g.right_radius * u.right, sl = g.left_radius * u.left;
  return {(sr + sl) / 2.0, 0.0, (sr - sl) / g.wheel_base};
}

// The wheel rates that give twist t (t.vy is ignored: a differential drive cannot move sideways).
inline WheelRates2 DiffInverse(const DiffDriveGeometry& g, const Twist& t) {
  return {(t.vx - t.w * g.wheel_base / 2.0) / g.left_radius,
          (t.vx + t.w * g.wheel_base / 2.0) / g.right_radius};
}

}  // namespace dsloc
