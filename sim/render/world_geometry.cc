// The static world as flat shapes for drawing, from the Box2D static fixtures.
// Source: Box2D 2.4 shapes (polygon, circle, edge, chain).
#include "sim/render/world_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dsloc {
namespace {

Vec2 ToVec(const b2Transform& xf, const b2Vec2& p) {
  const b2Vec2 q = b2Mul(xf, p);
  return {q.x, q.y};
}

void Grow(WorldGeometry& g, Vec2 p) {
  g.min = {std::min(g.min.x, p.x), std::min(g.min.y, p.y)};
  g.max = {std::max(g.max.x, p.x), std::max(g.max.y, p.y)};
}

void AddFixture(WorldGeometry& g, const b2Fixture* f) {
  const b2Transform& xf = f->GetBody()->GetTransform();
  const SolidKind kind =
      PhysicsWorld::TagOf(f).height >= kWallHeight ? SolidKind::kWall : SolidKind::kExhibit;
  const b2Shape* shape = f->GetShape();
  switch (shape->GetType()) {
    case b2Shape::e_polygon: {
      const auto* p = static_cast<const b2PolygonShape*>(shape);
      const Vec2 v0 = ToVec(xf, p->m_vertices[0]);
      for (int i = 1; i + 1 < p->m_count; ++i) {
        g.triangles.push_back(
            {v0, ToVec(xf, p->m_vertices[i]), ToVec(xf, p->m_vertices[i + 1]), kind});
      }
      for (int i = 0; i < p->m_count; ++i) Grow(g, ToVec(xf, p->m_vertices[i]));
      break;
    }
    case b2Shape::e_circle: {
      const auto* c = static_cast<const b2CircleShape*>(shape);
      const Vec2 center = ToVec(xf, c->m_p);
      const double r = c->m_radius;
      constexpr int kSides = 48;
      for (int i = 0; i < kSides; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / kSides;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
        g.triangles.push_back({center, center + r * Vec2{std::cos(a0), std::sin(a0)},
                               center + r * Vec2{std::cos(a1), std::sin(a1)}, kind});
      }
      Grow(g, center - Vec2{r, r});
      Grow(g, center + Vec2{r, r});
      break;
    }
    case b2Shape::e_edge: {
      const auto* e = static_cast<const b2EdgeShape*>(shape);
      const Vec2 a = ToVec(xf, e->m_vertex1), b = ToVec(xf, e->m_vertex2);
      g.segments.push_back({a, b, kind});
      Grow(g, a);
      Grow(g, b);
      break;
    }
    case b2Shape::e_chain: {
      const auto* ch = static_cast<const b2ChainShape*>(shape);
      for (int i = 0; i + 1 < ch->m_count; ++i) {
        const Vec2 a = ToVec(xf, ch->m_vertices[i]), b = ToVec(xf, ch->m_vertices[i + 1]);
        g.segments.push_back({a, b, kind});
        Grow(g, a);
        Grow(g, b);
      }
      break;
    }
    default:
      break;
  }
}

}  // namespace

WorldGeometry ExtractWorldGeometry(const PhysicsWorld& world) {
  WorldGeometry g;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  g.min = {kInf, kInf};
  g.max = {-kInf, -kInf};
  for (const b2Body* b = world.world().GetBodyList(); b; b = b->GetNext()) {
    if (b->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) AddFixture(g, f);
  }
  if (!(g.min.x <= g.max.x)) {  // nothing static: a unit square at the origin
    g.min = {0.0, 0.0};
    g.max = {1.0, 1.0};
  }
  return g;
}

}  // namespace dsloc
