// The static world as flat shapes for drawing: filled triangles, outlined segments and bounds,
// taken from the Box2D static fixtures. Source: Box2D 2.4 shapes (polygon, circle, edge, chain).
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "sim/physics_world.h"

namespace dsloc {

enum class SolidKind : unsigned char { kWall, kExhibit };

struct SolidTriangle {
  Vec2 a, b, c;
  SolidKind kind = SolidKind::kWall;
};

struct SolidSegment {
  Vec2 a, b;
  SolidKind kind = SolidKind::kWall;
};

struct WorldGeometry {
  std::vector<SolidTriangle> triangles;
  std::vector<SolidSegment> segments;  // edges and chains (e.g. bitmap outlines)
  Vec2 min{0.0, 0.0}, max{1.0, 1.0};   // bounds of everything above
};

// Fixtures at least this tall count as walls, lower ones as exhibits (drawn in another colour).
inline constexpr double kWallHeight = 2.0;  // m

// Every static fixture of `world`, in fixture-list order; circles become 48-gons.
WorldGeometry ExtractWorldGeometry(const PhysicsWorld& world);

}  // namespace dsloc
