// The pedestrians of a run, driven by social forces and scheduled events.
// Source: Helbing & Molnar (1995); Helbing, Farkas & Vicsek (2000); Moussaid et al. (2010).
#include "sim/crowd.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dsloc {
namespace {

Vec2 V(b2Vec2 v) { return {v.x, v.y}; }
b2Vec2 B2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

}  // namespace

Crowd::Crowd(const CrowdSpec& spec, std::uint64_t seed) : spec_(spec) {
  walkers_.resize(spec.walkers.size());
  for (std::size_t i = 0; i < spec.walkers.size(); ++i) {
    Walker& w = walkers_[i];
    w.spec = spec.walkers[i];
    // One stream per walker: adding walker n+1 never changes walkers 0..n.
    Rng rng = Rng::Stream(seed, "pedestrian/" + std::to_string(i));
    const double sampled_speed = std::clamp(rng.Normal(spec.mean_speed, spec.speed_sd), 0.5, 2.2);
    const double sampled_radius = rng.Uniform(spec.min_radius, spec.max_radius);
    w.speed = w.spec.speed.value_or(sampled_speed);
    w.radius = w.spec.radius.value_or(sampled_radius);
  }
}

Vec2 Crowd::DesiredVelocity(Walker& w, double time, Vec2 robot, bool& gathering) const {
  gathering = false;
  const Vec2 pos = V(w.body->GetPosition());
  auto towards = [&](Vec2 goal, double slow_radius) {
    const Vec2 d = goal - pos;
    const double dist = d.Norm();
    if (dist < 1e-6) return Vec2{};
    const double speed = w.speed * std::min(1.0, dist / slow_radius);
    return (speed / dist) * d;
  };
  if (const auto& g = w.spec.gather) {
    if (time >= g->from && time < g->until) {
      gathering = true;
      const Vec2 target = g->target_robot ? robot : g->point;
      const Vec2 slot =
          target + g->ring_radius * Vec2{std::cos(g->slot_angle), std::sin(g->slot_angle)};
      const Vec2 v = towards(slot, 0.3);
      if ((slot - pos).Norm() < 0.15) {
        w.heading = std::atan2(target.y - pos.y, target.x - pos.x);
        return {};
      }
      return v;
    }
    if (time >= g->until && g->leave_to) {
      w.leaving = true;
      return towards(*g->leave_to, 0.3);
    }
  }
  if (w.spec.route.empty() || w.next >= w.spec.route.size()) return {};
  const Vec2 goal = w.spec.route[w.next];
  if ((goal - pos).Norm() < spec_.waypoint_tolerance) {
    ++w.next;
    if (w.next >= w.spec.route.size()) {
      if (w.spec.loop) {
        w.next = 0;
      } else {
        return {};
      }
    }
  }
  return towards(w.spec.route[w.next], 0.3);
}

void Crowd::Update(PhysicsWorld& world, double time, Vec2 robot, bool recompute_forces) {
  // Spawn and despawn on schedule (in spec order: deterministic).
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    Walker& w = walkers_[i];
    if (w.done) continue;
    if (!w.body && time >= w.spec.spawn_time && time < w.spec.despawn_time) {
      w.body = world.CreateCircleBody(w.spec.start, w.radius, spec_.mass,
                                      {BodyKind::kPedestrian, static_cast<int>(i), spec_.height});
      w.body->SetLinearDamping(0.0f);
    }
    if (w.body) {
      const bool at_end = !w.spec.loop && w.spec.despawn_at_end && !w.spec.route.empty() &&
                          w.next >= w.spec.route.size();
      const bool left =
          w.leaving && w.spec.gather && w.spec.gather->leave_to &&
          (V(w.body->GetPosition()) - *w.spec.gather->leave_to).Norm() < spec_.waypoint_tolerance;
      if (time >= w.spec.despawn_time || at_end || left) {
        world.DestroyBody(w.body);
        w.body = nullptr;
        w.done = true;
      }
    }
  }
  // Social forces from the state at the start of the tick, for every walker, then applied
  // together. They are recomputed at spec.force_hz and held in between (walkers re-decide at
  // that rate, as in pedsim); the physics integrates them every tick.
  if (recompute_forces || accel_.size() != walkers_.size()) {
    accel_ = ComputeAccelerations(world, time, robot);
  }
  const SocialForceParams& p = spec_.params;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    Walker& w = walkers_[i];
    if (!w.body) continue;
    w.body->ApplyForceToCenter(B2(w.body->GetMass() * accel_[i]), true);
    const Vec2 v = V(w.body->GetLinearVelocity());
    const double vmax = p.max_speed_factor * w.speed;
    if (v.Norm() > vmax) w.body->SetLinearVelocity(B2((vmax / v.Norm()) * v));
    if (v.Norm() > 0.05 && !w.standing) w.heading = std::atan2(v.y, v.x);
  }
}

std::vector<Vec2> Crowd::ComputeAccelerations(const PhysicsWorld& world, double time, Vec2 robot) {
  std::vector<Neighbour> people;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    if (!walkers_[i].body) continue;
    people.push_back({V(walkers_[i].body->GetPosition()), V(walkers_[i].body->GetLinearVelocity()),
                      walkers_[i].radius});
    index.push_back(i);
  }
  const SocialForceParams& p = spec_.params;
  std::vector<Vec2> accel(walkers_.size());
  for (std::size_t a = 0; a < people.size(); ++a) {
    Walker& w = walkers_[index[a]];
    bool gathering = false;
    const Vec2 desired = DesiredVelocity(w, time, robot, gathering);
    w.standing = gathering && desired.Norm() == 0.0;
    Vec2 acc = DrivingAcceleration(people[a].velocity, desired, p);
    // The robot repels walkers like a person (it is a Box2D body anyway, this keeps them polite).
    if (!gathering) {
      acc = acc +
            PersonRepulsion(people[a].position, people[a].velocity, w.radius, {robot, {}, 0.4}, p);
    }
    constexpr double kSlack = 0.5;
    if ((people[a].position - w.cache_at).Norm() > kSlack) {
      w.cache_at = people[a].position;
      w.nearby = world.StaticFixturesNear(w.cache_at, p.obstacle_reach + kSlack);
    }
    for (const ObstaclePoint& o :
         PhysicsWorld::NearbyAmong(w.nearby, people[a].position, p.obstacle_reach)) {
      acc = acc + ObstacleRepulsion(people[a].position, w.radius, o.point, o.distance, p);
    }
    // Group cohesion: pulled towards the centroid of the rest of the group when far from it.
    if (w.spec.group >= 0) {
      Vec2 sum{};
      int n = 0;
      for (std::size_t b = 0; b < people.size(); ++b) {
        if (b != a && walkers_[index[b]].spec.group == w.spec.group) {
          sum = sum + people[b].position;
          ++n;
        }
      }
      if (n > 0) {
        const Vec2 d = (1.0 / n) * sum - people[a].position;
        const double excess = d.Norm() - 0.5 * std::sqrt(static_cast<double>(n + 1));
        if (excess > 0.0) acc = acc + (p.group_strength * excess / d.Norm()) * d;
      }
    }
    accel[index[a]] = acc;
  }
  // Person-person repulsion, one exponential per pair.
  const double reach2 = p.interaction_radius * p.interaction_radius;
  for (std::size_t a = 0; a < people.size(); ++a) {
    for (std::size_t b = a + 1; b < people.size(); ++b) {
      const Vec2 d = people[b].position - people[a].position;
      if (Dot(d, d) > reach2) continue;
      const PairForce f = MutualRepulsion(people[a], people[b], p);
      accel[index[a]] = accel[index[a]] + f.on_first;
      accel[index[b]] = accel[index[b]] + f.on_second;
    }
  }
  return accel;
}

std::vector<PedestrianState> Crowd::States() const {
  std::vector<PedestrianState> out;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    const Walker& w = walkers_[i];
    if (!w.body) continue;
    const bool gathering = w.spec.gather.has_value() && !w.leaving;
    out.push_back({static_cast<int>(i), V(w.body->GetPosition()), V(w.body->GetLinearVelocity()),
                   w.heading, w.radius, gathering});
  }
  return out;
}

int Crowd::ActiveCount() const {
  return static_cast<int>(std::count_if(walkers_.begin(), walkers_.end(),
                                        [](const Walker& w) { return w.body != nullptr; }));
}

}  // namespace dsloc
