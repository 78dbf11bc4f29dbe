// The pedestrians of a run: rigid discs driven by social forces along routes, in groups, spawned
// and removed on schedule, gathering around a target, kept out of walls, the robot and each
// other by contact projection. Source: Helbing & Molnar (1995), sim/crowd_spec.h.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "core/common/random.h"
#include "sim/crowd_spec.h"
#include "sim/discs_in_view.h"
#include "sim/physics_world.h"
#include "sim/spatial_hash.h"

namespace dsloc {

struct PedestrianState {
  int id;
  Vec2 position;
  Vec2 velocity;
  double heading;
  double radius;
  bool gathering;  // standing at (or walking to) a gather slot
};

// The robot as the crowd sees it.
struct CrowdRobot {
  Vec2 position;                 // true position: the target of gather events, a repeller
  const b2Body* body = nullptr;  // its fixtures stop walkers (none: nothing to bump into)
};

class Crowd {
 public:
  Crowd(const CrowdSpec& spec, std::uint64_t seed);

  // One tick of dt seconds: spawns/despawns on schedule, evaluates the social forces (when
  // `recompute_forces`, at CrowdSpec::force_hz; held in between), integrates the walkers
  // (semi-implicit Euler, speed capped) and resolves their contacts with each other, the static
  // geometry and the robot. Walkers never move the robot, nor does the physics step move them.
  void Update(const PhysicsWorld& world, double time, double dt, const CrowdRobot& robot,
              bool recompute_forces = true);

  std::vector<PedestrianState> States() const;  // active walkers, in id order
  // The active walkers as the lasers see them, in id order (kept up to date by Update).
  const std::vector<PedestrianDisc>& Discs() const { return discs_; }
  int ActiveCount() const { return static_cast<int>(discs_.size()); }

 private:
  struct Walker {
    WalkerSpec spec;
    double speed = 1.34;
    double radius = 0.3;
    bool active = false;
    Vec2 position;
    Vec2 velocity;
    bool done = false;     // despawned; never comes back
    std::size_t next = 0;  // index of the next waypoint
    bool leaving = false;
    bool standing = false;  // at its gather slot, facing the target
    // Static shapes near `cache_at`, refreshed when the walker has moved half a metre.
    Vec2 cache_at{1e300, 1e300};
    std::vector<int> nearby;  // shapes of PhysicsWorld::static_geometry()
    // A lower bound of the distance from the centre to static geometry (m), lowered by every
    // move: the walls are looked up only when it may have fallen below what matters (the
    // obstacle force's reach, or touching).
    double static_gap = 0.0;
    // The heading is the direction of this vector (atan2 taken only when states are read).
    Vec2 facing{1.0, 0.0};
  };
  void Schedule(double time);
  // The nearest points of the static fixtures within the obstacle reach + kLookBeyond of `at`
  // into obstacles_ (nearest first), the walker's cache of fixtures refreshed when it has moved
  // away, and its static gap set.
  static constexpr double kLookBeyond = 0.1;
  void LookAround(const PhysicsWorld& world, Walker& w, Vec2 at);
  Vec2 DesiredVelocity(Walker& w, double time, Vec2 robot, bool& gathering) const;
  void ComputeAccelerations(const PhysicsWorld& world, double time, Vec2 robot);
  void Integrate(double dt);
  void ResolveContacts(const PhysicsWorld& world, const CrowdRobot& robot);

  CrowdSpec spec_;
  std::vector<Walker> walkers_;
  std::vector<Vec2> accel_;  // per walker, held between force updates
  // Per tick, reused: the active walkers (indices into walkers_) and their positions at the
  // start of the tick, scratch lists, and the lasers' view of them.
  std::vector<std::size_t> active_;
  std::vector<Vec2> start_positions_;
  // The pairs of walkers (indices into walkers_, in double-loop order) within the interaction
  // radius plus a skin when the list was made; made again when the walkers change or one has
  // moved half the skin since (a Verlet neighbour list: no pair that can interact is missing).
  void RefreshPairs();
  // Walkers i and j are within `margin` of touching.
  bool WithinOfTouching(std::size_t i, std::size_t j, double margin) const {
    const Vec2 d = walkers_[j].position - walkers_[i].position;
    const double reach = walkers_[i].radius + walkers_[j].radius + margin;
    return Dot(d, d) < reach * reach;
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::vector<std::size_t> paired_;  // the active walkers when the pairs were made
  std::vector<Vec2> paired_at_;      // and where they were
  // Of pairs_, those that may come within the contact margin of touching before the list is made
  // again (within 1 m of touching when it was made).
  std::vector<std::pair<std::size_t, std::size_t>> close_pairs_;
  std::vector<std::pair<std::size_t, std::size_t>> touching_;  // of close_pairs_, this tick
  SpatialHash hash_;
  std::vector<std::size_t> near_;
  std::vector<ObstaclePoint> obstacles_;
  std::vector<const b2Fixture*> robot_fixtures_;
  std::vector<PedestrianDisc> discs_;
};

}  // namespace dsloc
