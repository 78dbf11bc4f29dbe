// The Box2D 2.4 world: static geometry from a WorldDescription, dynamic bodies for robots,
// height-aware ray casts for lasers, and nearest-obstacle queries for walkers.
// Source: Box2D 2.4 manual (b2World, b2Body, b2Fixture, RayCast, QueryAABB).
#pragma once

#include <box2d/box2d.h>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "sim/static_geometry.h"
#include "sim/world_description.h"

namespace dsloc {

enum class BodyKind : std::uint8_t { kStatic, kRobot, kPedestrian };

// What a fixture is, stored in b2FixtureUserData::pointer as an index into the world's tags.
struct FixtureTag {
  BodyKind kind = BodyKind::kStatic;
  int owner = -1;       // robot or pedestrian id; -1 for static geometry
  double height = 2.5;  // m; a laser mounted at z sees this fixture when z < height
  // Static geometry: the world element (wall, box, arc, ...) the fixture is a piece of; a
  // bitmap's edges are each an element of their own. Walkers feel one force per element.
  int obstacle = -1;
};

struct RayHit {
  double range;  // m, +inf when nothing within max_range
  BodyKind kind;
  int owner;
};

// World bounds of all static geometry.
struct Bounds {
  Vec2 min, max;
};

class PhysicsWorld {
 public:
  // Builds the static geometry; `bitmap` is the decoded map of description.bitmap_yaml, if any.
  explicit PhysicsWorld(const WorldDescription& description,
                        const std::optional<OccupancyGrid>& bitmap = std::nullopt);
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  b2Body* CreateCircleBody(Vec2 position, double radius, double mass, FixtureTag tag);
  b2Body* CreatePolygonBody(const Pose2& pose, const std::vector<Vec2>& vertices, double mass,
                            FixtureTag tag);
  void DestroyBody(b2Body* body) { world_.DestroyBody(body); }

  // Fixed-step integration with fixed solver iterations (deterministic).
  void Step(double dt);

  // The nearest fixture along the ray that a laser at height z sees, ignoring body `ignore`:
  // static geometry through static_geometry(), other bodies through Box2D.
  RayHit RayCast(Vec2 origin, double angle, double max_range, double z, const b2Body* ignore) const;
  // The same along a unit direction.
  RayHit RayCast(Vec2 origin, Vec2 dir, double max_range, double z, const b2Body* ignore) const;

  // Nearest points on static geometry within `radius` of p (one per fixture, sorted by distance).
  std::vector<ObstaclePoint> NearbyStatic(Vec2 p, double radius) const;
  // The static fixtures as exact primitives (laser casts and walkers' nearest points use them).
  const StaticGeometry& static_geometry() const { return *static_; }
  // The nearest point of one fixture's outline to p (world frame; distance 0 inside a solid).
  static ObstaclePoint NearestOnFixture(const b2Fixture* f, Vec2 p);
  // The nearest points of any bodies' `candidates` within `radius` of p (one per fixture,
  // nearest first) into `out` (cleared first, so a caller that keeps it allocates nothing).
  static void NearbyAmong(const std::vector<const b2Fixture*>& candidates, Vec2 p, double radius,
                          std::vector<ObstaclePoint>& out);

  // Marks every cell that static geometry covers as occupied, the rest free.
  OccupancyGrid Rasterize(double resolution, double margin) const;
  Bounds StaticBounds() const;

  const b2World& world() const { return world_; }
  static const FixtureTag& TagOf(const b2Fixture* f);

 private:
  void AddStaticBox(Vec2 center, double hx, double hy, double angle, double height);
  void AddWall(const Wall& w);
  void AddBitmap(const OccupancyGrid& grid, double height);
  b2FixtureUserData Tag(FixtureTag tag);

  b2World world_;
  b2Body* ground_ = nullptr;
  int obstacle_ = -1;                       // the element whose fixtures are being added
  std::unique_ptr<StaticGeometry> static_;  // of ground_'s fixtures, made once they are all in
  std::deque<FixtureTag> tags_;             // stable addresses; index order = creation order
};

}  // namespace dsloc
