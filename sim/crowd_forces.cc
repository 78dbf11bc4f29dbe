// The social forces on every walker of the crowd at one instant.
// Source: Helbing & Molnar (1995); Helbing, Farkas & Vicsek (2000); Moussaid et al. (2010).
#include <cmath>

#include "sim/crowd.h"

namespace dsloc {

void Crowd::LookAround(const PhysicsWorld& world, Walker& w, Vec2 at) {
  // The cache holds every fixture within kSlack + kLook of the walker while it stays within
  // kSlack of where the cache was made.
  constexpr double kSlack = 0.5;
  const double look = spec_.params.obstacle_reach + kLookBeyond;
  if ((at - w.cache_at).Norm() > kSlack) {
    w.cache_at = at;
    world.static_geometry().ShapesNear(w.cache_at, look + kSlack, w.nearby);
  }
  world.static_geometry().NearbyAmong(w.nearby, at, look, obstacles_);
  w.static_gap = obstacles_.empty() ? look : obstacles_.front().distance;
}

void Crowd::ComputeAccelerations(const PhysicsWorld& world, double time, Vec2 robot) {
  const SocialForceParams& p = spec_.params;
  accel_.assign(walkers_.size(), Vec2{});
  for (std::size_t a = 0; a < active_.size(); ++a) {
    Walker& w = walkers_[active_[a]];
    const Vec2 position = start_positions_[a];
    bool gathering = false;
    const Vec2 desired = DesiredVelocity(w, time, robot, gathering);
    w.standing = gathering && desired.Norm() == 0.0;
    Vec2 acc = DrivingAcceleration(w.velocity, desired, p);
    // The robot repels walkers like a person; its outline also stops them (contacts).
    if (!gathering) {
      acc = acc + PersonRepulsion(position, w.velocity, w.radius, {robot, {}, 0.4}, p);
    }
    // Obstacles within reach push (nearest first); none is within reach while the gap lasts.
    if (w.static_gap < p.obstacle_reach) {
      LookAround(world, w, position);
      for (const ObstaclePoint& o : obstacles_) {
        if (o.distance > p.obstacle_reach) break;
        acc = acc + ObstacleRepulsion(position, w.radius, o.point, o.distance, p);
      }
    }
    // Group cohesion: pulled towards the centroid of the rest of the group when far from it.
    if (w.spec.group >= 0) {
      Vec2 sum{};
      int n = 0;
      for (std::size_t b = 0; b < active_.size(); ++b) {
        if (b != a && walkers_[active_[b]].spec.group == w.spec.group) {
          sum = sum + start_positions_[b];
          ++n;
        }
      }
      if (n > 0) {
        const Vec2 d = (1.0 / n) * sum - position;
        const double excess = d.Norm() - 0.5 * std::sqrt(static_cast<double>(n + 1));
        if (excess > 0.0) acc = acc + (p.group_strength * excess / d.Norm()) * d;
      }
    }
    accel_[active_[a]] = acc;
  }
  // Person-person repulsion, one exponential per pair within the interaction radius, the pairs
  // in the order of a double loop over the walkers (the list holds every pair that near).
  const double reach2 = p.interaction_radius * p.interaction_radius;
  for (const auto& [i, j] : pairs_) {
    const Walker& a = walkers_[i];
    const Walker& b = walkers_[j];
    const Vec2 d = a.position - b.position;
    if (Dot(d, d) > reach2) continue;  // MutualRepulsion's own cut-off, tested here first
    const PairForce f =
        MutualRepulsion({a.position, a.velocity, a.radius}, {b.position, b.velocity, b.radius}, p);
    accel_[i] = accel_[i] + f.on_first;
    accel_[j] = accel_[j] + f.on_second;
  }
}

}  // namespace dsloc
