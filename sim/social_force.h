// The social force model for pedestrians: driving force, exponential repulsion from other people
// (anisotropic) and from obstacles, and group cohesion. Source: Helbing & Molnar (1995),
// Helbing, Farkas & Vicsek (2000), Moussaid et al. (2010) for group attraction.
#pragma once

#include <cmath>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

struct SocialForceParams {
  double relaxation_time = 0.5;     // s (tau)
  double person_strength = 4.0;     // m/s^2 (A / m) at contact
  double person_range = 0.35;       // m (B)
  double anisotropy = 0.35;         // lambda: weight of people behind
  double obstacle_strength = 6.0;   // m/s^2
  double obstacle_range = 0.2;      // m
  double group_strength = 1.0;      // m/s^2 per m beyond the group radius
  double interaction_radius = 2.0;  // m; farther people are ignored (force < 2 % of contact)
  double obstacle_reach = 1.0;      // m; farther obstacles are ignored (force < 0.3 % of contact)
  double max_speed_factor = 1.3;    // speed is capped at factor * desired speed
};

struct Neighbour {
  Vec2 position;
  Vec2 velocity;
  double radius;
};

// Acceleration of a walker (per unit mass).
//   driving:  (v0 e - v) / tau                                 (Helbing & Molnar eq. 2)
//   people:   A exp((r_ij - d_ij)/B) n_ij w(phi)               (Helbing et al. 2000, eq. 3)
//             w(phi) = lambda + (1 - lambda)(1 + cos phi)/2
//   walls:    A_w exp((r_i - d_iW)/B_w) n_iW
// Inline: the crowd evaluates them for every walker and pair 50 times a simulated second.
inline Vec2 DrivingAcceleration(Vec2 velocity, Vec2 desired_velocity, const SocialForceParams& p) {
  return (1.0 / p.relaxation_time) * (desired_velocity - velocity);
}

// w(phi) = lambda + (1 - lambda)(1 + cos phi)/2, phi between my velocity and the direction to
// the other person (n points from the other towards me).
inline double Anisotropy(Vec2 velocity, Vec2 n, double lambda) {
  const double speed = velocity.Norm();
  if (speed < 1e-6) return 1.0;
  const double cos_phi = -Dot(n, velocity) / speed;
  return lambda + (1.0 - lambda) * (1.0 + cos_phi) / 2.0;
}

// Both sides of one person-person interaction: the exponential is shared, the anisotropy
// weight is each walker's own. Zero beyond the interaction radius.
struct PairForce {
  Vec2 on_first;
  Vec2 on_second;
};
inline PairForce MutualRepulsion(const Neighbour& first, const Neighbour& second,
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

inline Vec2 PersonRepulsion(Vec2 position, Vec2 velocity, double radius, const Neighbour& other,
                            const SocialForceParams& p) {
  return MutualRepulsion({position, velocity, radius}, other, p).on_first;
}

inline Vec2 ObstacleRepulsion(Vec2 position, double radius, Vec2 obstacle_point, double distance,
                              const SocialForceParams& p) {
  const Vec2 d = position - obstacle_point;
  const double n_len = d.Norm();
  if (n_len < 1e-9) return {};
  const Vec2 n = (1.0 / n_len) * d;
  return (p.obstacle_strength * std::exp((radius - distance) / p.obstacle_range)) * n;
}

}  // namespace dsloc
