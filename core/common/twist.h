// A planar body velocity: vx, vy in the body frame (REP-103: x forward, y left) and w about z.
// Source: geometry_msgs/Twist restricted to the plane.
#pragma once

namespace dsloc {

struct Twist {
  double vx = 0.0;  // m/s, forward
  double vy = 0.0;  // m/s, left (holonomic robots only)
  double w = 0.0;   // rad/s, counter-clockwise
  friend bool operator==(const Twist&, const Twist&) = default;
};

}  // namespace dsloc
