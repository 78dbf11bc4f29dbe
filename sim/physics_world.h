// The Box2D 2.4 world: static geometry from a WorldDescription, dynamic bodies for robots and
// pedestrians, height-aware ray casts for lasers, and nearest-obstacle queries for walkers.
// Source: Box2D 2.4 manual (b2World, b2Body, b2Fixture, RayCast, QueryAABB).
#pragma once

#include <box2d/box2d.h>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "sim/world_description.h"

namespace dsloc {

enum class BodyKind : std::uint8_t { kStatic, kRobot, kPedestrian };

// What a fixture is, stored in b2FixtureUserData::pointer as an index into the world's tags.
struct FixtureTag {
  BodyKind kind = BodyKind::kStatic;
  int owner = -1;       // robot or pedestrian id; -1 for static geometry
  double height = 2.5;  // m; a laser mounted at z sees this fixture when z < height
};

struct RayHit {
  double range;  // m, +inf when nothing within max_range
  BodyKind kind;
  int owner;
};

struct ObstaclePoint {
  Vec2 point;       // nearest point on the obstacle's outline
  double distance;  // m from the query point (0 when inside)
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

  // The nearest fixture along the ray that a laser at height z sees, ignoring body `ignore`.
  RayHit RayCast(Vec2 origin, double angle, double max_range, double z, const b2Body* ignore) const;

  // Nearest points on static geometry within `radius` of p (one per fixture, sorted by distance).
  std::vector<ObstaclePoint> NearbyStatic(Vec2 p, double radius) const;
  // The same restricted to `candidates` (a superset found earlier with StaticFixturesNear).
  static std::vector<ObstaclePoint> NearbyAmong(const std::vector<const b2Fixture*>& candidates,
                                                Vec2 p, double radius);
  // The same into `out` (cleared first), so a caller that keeps `out` allocates nothing.
  static void NearbyAmong(const std::vector<const b2Fixture*>& candidates, Vec2 p, double radius,
                          std::vector<ObstaclePoint>& out);
  // Static fixtures whose bounding boxes come within `radius` of p, in tree order.
  std::vector<const b2Fixture*> StaticFixturesNear(Vec2 p, double radius) const;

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
  std::deque<FixtureTag> tags_;  // stable addresses; index order = creation order
};

}  // namespace dsloc
