// The pedestrians of a run: Box2D bodies driven by social forces along routes, in groups, spawned
// and removed on schedule, gathering around a target. Source: Helbing & Molnar (1995),
// sim/crowd_spec.h.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "core/common/random.h"
#include "sim/crowd_spec.h"
#include "sim/physics_world.h"

namespace dsloc {

struct PedestrianState {
  int id;
  Vec2 position;
  Vec2 velocity;
  double heading;
  double radius;
  bool gathering;  // standing at (or walking to) a gather slot
};

class Crowd {
 public:
  Crowd(const CrowdSpec& spec, std::uint64_t seed);

  // Spawns/despawns on schedule and applies this tick's social forces (before the physics step).
  // `robot` is the robot's true position, the target of gather events. Social forces are
  // recomputed when `recompute_forces` (at CrowdSpec::force_hz) and held in between.
  void Update(PhysicsWorld& world, double time, Vec2 robot, bool recompute_forces = true);

  std::vector<PedestrianState> States() const;  // active walkers, in id order
  int ActiveCount() const;

 private:
  struct Walker {
    WalkerSpec spec;
    double speed = 1.34;
    double radius = 0.3;
    b2Body* body = nullptr;
    bool done = false;     // despawned; never comes back
    std::size_t next = 0;  // index of the next waypoint
    bool leaving = false;
    bool standing = false;  // at its gather slot, facing the target
    // Static fixtures near `cache_at`, refreshed when the walker has moved half a metre.
    Vec2 cache_at{1e300, 1e300};
    std::vector<const b2Fixture*> nearby;
    double heading = 0.0;
  };
  Vec2 DesiredVelocity(Walker& w, double time, Vec2 robot, bool& gathering) const;
  std::vector<Vec2> ComputeAccelerations(const PhysicsWorld& world, double time, Vec2 robot);

  CrowdSpec spec_;
  std::vector<Walker> walkers_;
  std::vector<Vec2> accel_;  // per walker, held between force updates
};

}  // namespace dsloc
