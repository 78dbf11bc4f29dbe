// The Box2D 2.4 world: static geometry, dynamic bodies, laser ray casts, obstacle queries.
// Source: Box2D 2.4 API (b2World::RayCast, QueryAABB, b2Shape::ComputeDistance-free geometry).
#include "sim/physics_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

b2Vec2 B2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

class ClosestVisibleHit : public b2RayCastCallback {
 public:
  ClosestVisibleHit(double z, const b2Body* ignore) : z_(z), ignore_(ignore) {}
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (f->GetBody() == ignore_ || f->GetBody()->GetType() == b2_staticBody) return -1.0f;
    const FixtureTag& t = PhysicsWorld::TagOf(f);
    if (!(z_ < t.height)) return -1.0f;
    if (fraction < fraction_) {
      fraction_ = fraction;
      tag_ = &t;
    }
    return fraction;
  }
  float fraction_ = 2.0f;
  const FixtureTag* tag_ = nullptr;

 private:
  double z_;
  const b2Body* ignore_;
};

}  // namespace

const FixtureTag& PhysicsWorld::TagOf(const b2Fixture* f) {
  return *reinterpret_cast<const FixtureTag*>(const_cast<b2Fixture*>(f)->GetUserData().pointer);
}

b2FixtureUserData PhysicsWorld::Tag(FixtureTag tag) {
  tags_.push_back(tag);
  b2FixtureUserData u;
  u.pointer = reinterpret_cast<uintptr_t>(&tags_.back());
  return u;
}

PhysicsWorld::PhysicsWorld(const WorldDescription& d, const std::optional<OccupancyGrid>& bitmap)
    : world_(b2Vec2(0.0f, 0.0f)) {
  b2BodyDef def;
  def.type = b2_staticBody;
  ground_ = world_.CreateBody(&def);
  for (const Wall& w : d.walls) {
    ++obstacle_;
    AddWall(w);
  }
  for (const Box& b : d.boxes) {
    ++obstacle_;
    AddStaticBox(b.center, b.size.x / 2.0, b.size.y / 2.0, b.angle, b.height);
  }
  for (const Circle& c : d.circles) {
    ++obstacle_;
    b2CircleShape shape;
    shape.m_p = B2(c.center);
    shape.m_radius = static_cast<float>(c.radius);
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.userData = Tag({BodyKind::kStatic, -1, c.height, obstacle_});
    ground_->CreateFixture(&fd);
  }
  for (const Polygon& p : d.polygons) {
    ++obstacle_;
    std::vector<b2Vec2> v;
    for (Vec2 q : p.vertices) v.push_back(B2(q));
    b2PolygonShape shape;
    shape.Set(v.data(), static_cast<int32>(v.size()));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.userData = Tag({BodyKind::kStatic, -1, p.height, obstacle_});
    ground_->CreateFixture(&fd);
  }
  for (const CurvedWall& a : d.arcs) {
    ++obstacle_;
    const double span = a.to - a.from;
    const int n = std::max(2, static_cast<int>(std::ceil(span * a.radius / 0.15)));
    for (int i = 0; i < n; ++i) {
      const double t0 = a.from + span * i / n, t1 = a.from + span * (i + 1) / n;
      const Vec2 p0 = a.center + a.radius * Vec2{std::cos(t0), std::sin(t0)};
      const Vec2 p1 = a.center + a.radius * Vec2{std::cos(t1), std::sin(t1)};
      const Vec2 mid = 0.5 * (p0 + p1);
      const double len = (p1 - p0).Norm();
      AddStaticBox(mid, len / 2.0 + a.thickness / 4.0, a.thickness / 2.0,
                   std::atan2(p1.y - p0.y, p1.x - p0.x), a.height);
    }
  }
  if (bitmap) AddBitmap(*bitmap, d.bitmap_height);
  try {
    static_ = std::make_unique<StaticGeometry>(*ground_, [](const b2Fixture* f) {
      return StaticGeometry::Tag{TagOf(f).height, TagOf(f).obstacle};
    });
  } catch (const std::invalid_argument& e) {
    // A world its lasers cannot be cast in is bad input, named as such (exit 2 in the CLI).
    throw InputError("world '" + d.name + "': " + e.what());
  }
}

void PhysicsWorld::AddStaticBox(Vec2 center, double hx, double hy, double angle, double height) {
  b2PolygonShape shape;
  shape.SetAsBox(static_cast<float>(hx), static_cast<float>(hy), B2(center),
                 static_cast<float>(angle));
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.userData = Tag({BodyKind::kStatic, -1, height, obstacle_});
  ground_->CreateFixture(&fd);
}

void PhysicsWorld::AddWall(const Wall& w) {
  const Vec2 d = w.to - w.from;
  const double length = d.Norm();
  const Vec2 u = (1.0 / length) * d;
  const double angle = std::atan2(d.y, d.x);
  const double half_t = w.thickness / 2.0;
  // Solid pieces between doors; the wall's own ends reach half a thickness further so corners
  // close.
  std::vector<Door> doors = w.doors;
  std::sort(doors.begin(), doors.end(), [](const Door& a, const Door& b) { return a.at < b.at; });
  double start = -half_t;
  auto piece = [&](double s0, double s1) {
    if (s1 - s0 <= 1e-6) return;
    AddStaticBox(w.from + (0.5 * (s0 + s1)) * u, (s1 - s0) / 2.0, half_t, angle, w.height);
  };
  for (const Door& door : doors) {
    const double a = door.at - door.width / 2.0, b = door.at + door.width / 2.0;
    piece(start, a);
    if (!door.open) {
      AddStaticBox(w.from + door.at * u, door.width / 2.0, std::min(0.025, half_t), angle,
                   w.height);
    }
    start = b;
  }
  piece(start, length + half_t);
}

void PhysicsWorld::AddBitmap(const OccupancyGrid& grid, double height) {
  // Every border between an occupied and a non-occupied cell becomes a two-sided edge, with
  // collinear neighbours merged: the walls sit exactly on the cells' edges.
  const auto occupied = [&](int x, int y) {
    return grid.Contains({x, y}) && grid.At({x, y}) == Cell::kOccupied;
  };
  const double r = grid.resolution();
  const auto add_edge = [&](Vec2 a, Vec2 b) {
    ++obstacle_;
    b2EdgeShape edge;
    edge.SetTwoSided(B2(grid.LocalToWorld(r * a)), B2(grid.LocalToWorld(r * b)));
    b2FixtureDef fd;
    fd.shape = &edge;
    fd.userData = Tag({BodyKind::kStatic, -1, height, obstacle_});
    ground_->CreateFixture(&fd);
  };
  for (int y = 0; y <= grid.height(); ++y) {  // horizontal borders below row y
    for (int x = 0; x < grid.width();) {
      if (occupied(x, y - 1) == occupied(x, y)) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < grid.width() && occupied(x, y - 1) != occupied(x, y) &&
             occupied(x, y) == occupied(start, y)) {
        ++x;
      }
      add_edge({static_cast<double>(start), static_cast<double>(y)},
               {static_cast<double>(x), static_cast<double>(y)});
    }
  }
  for (int x = 0; x <= grid.width(); ++x) {  // vertical borders left of column x
    for (int y = 0; y < grid.height();) {
      if (occupied(x - 1, y) == occupied(x, y)) {
        ++y;
        continue;
      }
      const int start = y;
      while (y < grid.height() && occupied(x - 1, y) != occupied(x, y) &&
             occupied(x, y) == occupied(x, start)) {
        ++y;
      }
      add_edge({static_cast<double>(x), static_cast<double>(start)},
               {static_cast<double>(x), static_cast<double>(y)});
    }
  }
}

b2Body* PhysicsWorld::CreateCircleBody(Vec2 position, double radius, double mass, FixtureTag tag) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = B2(position);
  def.fixedRotation = tag.kind == BodyKind::kPedestrian;
  def.bullet = false;
  b2Body* body = world_.CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(radius);
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = static_cast<float>(mass / (3.14159265358979323846 * radius * radius));
  fd.friction = 0.0f;
  fd.userData = Tag(tag);
  body->CreateFixture(&fd);
  return body;
}

b2Body* PhysicsWorld::CreatePolygonBody(const Pose2& pose, const std::vector<Vec2>& vertices,
                                        double mass, FixtureTag tag) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = B2(pose.Translation());
  def.angle = static_cast<float>(pose.theta);
  b2Body* body = world_.CreateBody(&def);
  std::vector<b2Vec2> v;
  double area2 = 0.0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    v.push_back(B2(vertices[i]));
    area2 += Cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  }
  b2PolygonShape shape;
  shape.Set(v.data(), static_cast<int32>(v.size()));
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.density = static_cast<float>(mass / (area2 / 2.0));
  fd.friction = 0.0f;
  fd.userData = Tag(tag);
  body->CreateFixture(&fd);
  return body;
}

void PhysicsWorld::Step(double dt) {
  world_.Step(static_cast<float>(dt), /*velocityIterations=*/8, /*positionIterations=*/3);
}

RayHit PhysicsWorld::RayCast(Vec2 origin, double angle, double max_range, double z,
                             const b2Body* ignore) const {
  return RayCast(origin, Vec2{std::cos(angle), std::sin(angle)}, max_range, z, ignore);
}

RayHit PhysicsWorld::RayCast(Vec2 origin, Vec2 dir, double max_range, double z,
                             const b2Body* ignore) const {
  const double wall = static_->RayCast(origin, dir, max_range, z);
  RayHit hit{wall, BodyKind::kStatic, -1};
  // Bodies other than the ground and the one ignored: Box2D, up to the wall.
  const int others = world_.GetBodyCount() - 1 - (ignore != nullptr ? 1 : 0);
  if (others > 0) {
    const double reach = std::isinf(wall) ? max_range : wall;
    ClosestVisibleHit cb(z, ignore);
    world_.RayCast(&cb, B2(origin), B2(origin + reach * dir));
    if (cb.tag_ != nullptr) {
      const double range = static_cast<double>(cb.fraction_) * reach;
      if (range < hit.range) hit = {range, cb.tag_->kind, cb.tag_->owner};
    }
  }
  return hit;
}

std::vector<ObstaclePoint> PhysicsWorld::NearbyStatic(Vec2 p, double radius) const {
  std::vector<int> shapes;
  static_->ShapesNear(p, radius, shapes);
  std::vector<ObstaclePoint> out;
  static_->NearbyAmong(shapes, p, radius, out);
  return out;
}

Bounds PhysicsWorld::StaticBounds() const {
  Bounds b{{1e300, 1e300}, {-1e300, -1e300}};
  for (const b2Fixture* f = ground_->GetFixtureList(); f; f = f->GetNext()) {
    for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
      const b2AABB& a = f->GetAABB(c);
      b.min = {std::min(b.min.x, double{a.lowerBound.x}),
               std::min(b.min.y, double{a.lowerBound.y})};
      b.max = {std::max(b.max.x, double{a.upperBound.x}),
               std::max(b.max.y, double{a.upperBound.y})};
    }
  }
  return b;
}

}  // namespace dsloc
