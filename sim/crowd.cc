// The pedestrians of a run, driven by social forces and scheduled events.
// Source: Helbing & Molnar (1995); Helbing, Farkas & Vicsek (2000); Moussaid et al. (2010).
#include "sim/crowd.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dsloc {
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
  const Vec2 pos = w.position;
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
        w.facing = target - pos;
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

void Crowd::Schedule(double time) {
  // Spawn and despawn on schedule (in spec order: deterministic).
  for (Walker& w : walkers_) {
    if (w.done) continue;
    if (!w.active && time >= w.spec.spawn_time && time < w.spec.despawn_time) {
      w.active = true;
      w.position = w.spec.start;
      w.velocity = {};
    }
    if (w.active) {
      const bool at_end = !w.spec.loop && w.spec.despawn_at_end && !w.spec.route.empty() &&
                          w.next >= w.spec.route.size();
      const bool left = w.leaving && w.spec.gather && w.spec.gather->leave_to &&
                        (w.position - *w.spec.gather->leave_to).Norm() < spec_.waypoint_tolerance;
      if (time >= w.spec.despawn_time || at_end || left) {
        w.active = false;
        w.done = true;
      }
    }
  }
}

void Crowd::Update(const PhysicsWorld& world, double time, double dt, const CrowdRobot& robot,
                   bool recompute_forces) {
  Schedule(time);
  active_.clear();
  start_positions_.clear();
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    if (!walkers_[i].active) continue;
    active_.push_back(i);
    start_positions_.push_back(walkers_[i].position);
  }
  RefreshPairs();
  // Social forces from the state at the start of the tick, for every walker, then applied
  // together. They are recomputed at spec.force_hz and held in between (walkers re-decide at
  // that rate, as in pedsim); the motion is integrated every tick.
  if (recompute_forces || accel_.size() != walkers_.size()) {
    ComputeAccelerations(world, time, robot.position);
  }
  Integrate(dt);
  ResolveContacts(world, robot);
  discs_.clear();
  for (const std::size_t i : active_) {
    const Walker& w = walkers_[i];
    discs_.push_back({w.position, w.radius, spec_.height, static_cast<int>(i)});
  }
}

void Crowd::RefreshPairs() {
  // Half the skin is more than a walker moves in several ticks (<= 3 m/s).
  constexpr double kSkin = 0.5;
  bool fresh = paired_ == active_;
  for (std::size_t a = 0; fresh && a < active_.size(); ++a) {
    const Vec2 moved = start_positions_[a] - paired_at_[a];
    fresh = Dot(moved, moved) <= 0.25 * kSkin * kSkin;
  }
  if (fresh) return;
  paired_ = active_;
  paired_at_ = start_positions_;
  pairs_.clear();
  hash_.Build(start_positions_, spec_.params.interaction_radius + kSkin);
  for (std::size_t a = 0; a < active_.size(); ++a) {
    hash_.NeighboursAfter(a, near_);
    for (const std::size_t b : near_) pairs_.emplace_back(active_[a], active_[b]);
  }
  // Pairs that can come within the contact margin (0.1 m) of touching before the next list: each
  // walker moves <= half the skin by then, plus one tick's motion and pushes (< 0.25 m).
  constexpr double kCloseMargin = 1.0;
  close_pairs_.clear();
  for (const auto& [i, j] : pairs_) {
    if (WithinOfTouching(i, j, kCloseMargin)) close_pairs_.emplace_back(i, j);
  }
}

std::vector<PedestrianState> Crowd::States() const {
  std::vector<PedestrianState> out;
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    const Walker& w = walkers_[i];
    if (!w.active) continue;
    const bool gathering = w.spec.gather.has_value() && !w.leaving;
    out.push_back({static_cast<int>(i), w.position, w.velocity, std::atan2(w.facing.y, w.facing.x),
                   w.radius, gathering});
  }
  return out;
}

}  // namespace dsloc
