// Nearest outline points of Box2D fixtures (any body, in its current transform).
// Source: Ericson (2005), Real-Time Collision Detection, 5.1.2 (closest point on a segment).
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/physics_world.h"

namespace dsloc {
namespace {

b2Vec2 B2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 V(b2Vec2 v) { return {v.x, v.y}; }

}  // namespace

ObstaclePoint PhysicsWorld::NearestOnFixture(const b2Fixture* f, Vec2 p) {
  const b2Transform& xf = f->GetBody()->GetTransform();
  const b2Shape* s = f->GetShape();
  ObstaclePoint best{p, std::numeric_limits<double>::infinity()};
  auto consider = [&](Vec2 q) {
    const double d = (q - p).Norm();
    if (d < best.distance) best = {q, d};
  };
  switch (s->GetType()) {
    case b2Shape::e_circle: {
      const auto* c = static_cast<const b2CircleShape*>(s);
      const Vec2 centre = V(b2Mul(xf, c->m_p));
      const Vec2 d = p - centre;
      const double n = d.Norm();
      const Vec2 dir = n > 1e-12 ? (1.0 / n) * d : Vec2{1.0, 0.0};
      best = {centre + c->m_radius * dir, std::max(0.0, n - c->m_radius)};
      break;
    }
    case b2Shape::e_polygon: {
      const auto* poly = static_cast<const b2PolygonShape*>(s);
      for (int i = 0; i < poly->m_count; ++i) {
        const Vec2 a = V(b2Mul(xf, poly->m_vertices[i]));
        const Vec2 b = V(b2Mul(xf, poly->m_vertices[(i + 1) % poly->m_count]));
        consider(ClosestOnSegment(p, a, b));
      }
      if (const_cast<b2Fixture*>(f)->TestPoint(B2(p))) best.distance = 0.0;
      break;
    }
    case b2Shape::e_chain: {
      const auto* chain = static_cast<const b2ChainShape*>(s);
      for (int i = 0; i + 1 < chain->m_count; ++i) {
        consider(ClosestOnSegment(p, V(b2Mul(xf, chain->m_vertices[i])),
                                  V(b2Mul(xf, chain->m_vertices[i + 1]))));
      }
      break;
    }
    case b2Shape::e_edge: {
      const auto* e = static_cast<const b2EdgeShape*>(s);
      consider(ClosestOnSegment(p, V(b2Mul(xf, e->m_vertex1)), V(b2Mul(xf, e->m_vertex2))));
      break;
    }
    default:
      break;
  }
  return best;
}

void PhysicsWorld::NearbyAmong(const std::vector<const b2Fixture*>& candidates, Vec2 p,
                               double radius, std::vector<ObstaclePoint>& out) {
  out.clear();
  for (const b2Fixture* f : candidates) {
    // Cheap reject: the fixture's bounding box is farther than `radius`.
    const b2AABB& box = f->GetAABB(0);
    const double dx = std::max(0.0, std::max(box.lowerBound.x - p.x, p.x - box.upperBound.x));
    const double dy = std::max(0.0, std::max(box.lowerBound.y - p.y, p.y - box.upperBound.y));
    if (f->GetShape()->GetChildCount() == 1 && dx * dx + dy * dy > radius * radius) continue;
    const ObstaclePoint o = NearestOnFixture(f, p);
    if (o.distance <= radius) out.push_back(o);
  }
  SortNearestFirst(out);
}

}  // namespace dsloc
