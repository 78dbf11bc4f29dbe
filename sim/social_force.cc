// The social force model: driving, person and obstacle repulsion.
// Source: Helbing & Molnar (1995); Helbing, Farkas & Vicsek (2000).
#include "sim/social_force.h"

#include <cmath>

namespace dsloc {

Vec2 DrivingAcceleration(Vec2 velocity, Vec2 desired_velocity, const SocialForceParams& p) {
  return (1.0 / p.relaxation_time) * (desired_velocity - velocity);
}

namespace {

// w(phi) = lambda + (1 - lambda)(1 + cos phi)/2, phi between my velocity and the direction to
// the other person (n points from the other towards me).
double Anisotropy(Vec2 velocity, Vec2 n, double lambda) {
  const double speed = velocity.Norm();
  if (speed < 1e-6) return 1.0;
  const double cos_phi = -Dot(n, velocity) / speed;
  return lambda + (1.0 - lambda) * (1.0 + cos_phi) / 2.0;
}

}  // namespace

PairForce MutualRepulsion(const Neighbour& first, const Neighbour& second,
                          const SocialForceParams& p) {
  const Vec2 d = first.position - second.position;
  const double dist2 = Dot(d, d);
  if (dist2 < 1e-18 || dist2 > p.interaction_radius * p.interaction_radius) return {};
  const double dist = std::sqrt(dist2);
  const Vec2 n = (1.0 / dist) * d;  // from second towards first
  const double magnitude =
      p.person_strength * std::exp((first.radius + second.radius - dist) / p.person_range);
  return {(magnitude * Anisotropy(first.velocity, n, p.anisotropy)) * n,
          (-magnitude * Anisotropy(second.velocity, -1.0 * n, p.anisotropy)) * n};
}

Vec2 PersonRepulsion(Vec2 position, Vec2 velocity, double radius, const Neighbour& other,
                     const SocialForceParams& p) {
  return MutualRepulsion({position, velocity, radius}, other, p).on_first;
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
