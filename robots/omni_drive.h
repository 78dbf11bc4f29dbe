// Holonomic omnidirectional kinematics: body twist <-> wheel rates for N tangential wheels.
// Source: standard omni-wheel platform model (e.g. Siegwart & Nourbakhsh, ch. 3.2.5).
#pragma once

#include <vector>

#include "robots/twist.h"

namespace dsloc {

struct OmniGeometry {
  std::vector<double> angles;  // rad, wheel positions around the centre
  std::vector<double> radii;   // m, one per wheel
  double placement_radius;     // m
};

// Wheel i at angle a rolls along (-sin a, cos a): r_i u_i = -sin(a) vx + cos(a) vy + R w.
std::vector<double> OmniInverse(const OmniGeometry& g, const Twist& t);
// Least-squares body twist from N >= 3 wheel rates (exact for consistent rates).
Twist OmniForward(const OmniGeometry& g, const std::vector<double>& rates);

}  // namespace dsloc
