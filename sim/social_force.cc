// The social force model: driving, person and obstacle repulsion.
// Source: Helbing & Molnar (1995); Helbing, Farkas & Vicsek (2000).
#include "sim/social_force.h"

#include <cmath>

namespace dsloc {

Vec2 DrivingAcceleration(Vec2 velocity, Vec2 desired_velocity, const SocialForceParams& p) {
  return (1.0 / p.relaxation_time) * (desired_velocity - velocity);
}

Vec2 PersonRepulsion(Vec2 position, Vec2 velocity, double radius, const Neighbour& other,
                     const SocialForceParams& p) {
  const Vec2 d = position - other.position;
  const double dist = d.Norm();
  if (dist < 1e-9 || dist > p.interaction_radius) return {};
  const Vec2 n = (1.0 / dist) * d;  // from the other towards me
  const double magnitude =
      p.person_strength * std::exp((radius + other.radius - dist) / p.person_range);
  // Anisotropy: people ahead of me (against my walking direction) matter more.
  const double speed = velocity.Norm();
  double w = 1.0;
  if (speed > 1e-6) {
    const double cos_phi = -Dot(n, velocity) / speed;
    w = p.anisotropy + (1.0 - p.anisotropy) * (1.0 + cos_phi) / 2.0;
  }
  return (magnitude * w) * n;
}

Vec2 ObstacleRepulsion(Vec2 position, double radius, Vec2 obstacle_point, double distance,
                       const SocialForceParams& p) {
  const Vec2 d = position - obstacle_point;
  const double n_len = d.Norm();
  if (n_len < 1e-9) return {};
  const Vec2 n = (1.0 / n_len) * d;
  return (p.obstacle_strength * std::exp((radius - distance) / p.obstacle_range)) * n;
}

}  // namespace dsloc
