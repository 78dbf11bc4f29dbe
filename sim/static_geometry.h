// The world's static fixtures as exact double-precision primitives (polygon outlines, edges,
// circles) in a uniform grid: the first visible hit along a ray, the nearest points around a point.
// Source: Amanatides & Woo (1987) for the grid walk; Ericson (2005), secs. 5.1, 5.3, for the tests.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

struct ObstaclePoint {
  Vec2 point;         // nearest point on the obstacle's outline
  double distance;    // m from the query point (0 when inside)
  int obstacle = -1;  // the world element it lies on (StaticGeometry), -1 if not known
};

// The point of segment ab nearest to p.
Vec2 ClosestOnSegment(Vec2 p, Vec2 a, Vec2 b);
// Nearest first, ties by point (x, then y): the order of obstacle lists.
bool NearerObstacle(const ObstaclePoint& a, const ObstaclePoint& b);
// Sorts by NearerObstacle (an insertion sort: the lists are a handful long).
void SortNearestFirst(std::vector<ObstaclePoint>& points);

class StaticGeometry {
 public:
  // At most this many grid cells per axis (the cells grow beyond 1 m for larger worlds).
  static constexpr int kMaxCellsPerAxis = 2048;
  // At most this many (cell, primitive) entries, each primitive entered in every cell its
  // bounding box touches (std::invalid_argument beyond: 80 MB of entries).
  static constexpr double kMaxEntries = 2e7;

  // What the world says of a fixture: the height a laser must be below to see it, and the
  // obstacle (world element) it belongs to.
  struct Tag {
    double height;
    int obstacle;
  };
  // Every fixture of `ground` (a static body at the origin, as PhysicsWorld builds it), tagged
  // by `tag_of`.
  template <typename TagOf>
  StaticGeometry(const b2Body& ground, TagOf tag_of) {
    for (const b2Fixture* f = ground.GetFixtureList(); f; f = f->GetNext()) {
      AddFixture(*f->GetShape(), tag_of(f));
    }
    BuildGrid();
  }

  // The first outline a laser at height z sees along origin + t dir (dir a unit vector),
  // t <= max_range; +inf when none. A polygon or circle is seen only from outside (as Box2D's
  // ray casts), an edge from either side.
  double RayCast(Vec2 origin, Vec2 dir, double max_range, double z) const;

  // The shapes (one per fixture; an obstacle's shapes have consecutive ids) whose bounding boxes
  // come within `radius` of p, ascending.
  void ShapesNear(Vec2 p, double radius, std::vector<int>& out) const;
  // The nearest outline point of each obstacle among `shapes` (ascending ids, as ShapesNear gives
  // them) within `radius` of p, one per obstacle over all its shapes, nearest first (ties by
  // point).
  void NearbyAmong(const std::vector<int>& shapes, Vec2 p, double radius,
                   std::vector<ObstaclePoint>& out) const;

  int ShapeCount() const { return static_cast<int>(shapes_.size()); }

 private:
  enum class Kind : std::uint8_t { kPolygon, kCircle, kEdges };
  struct Shape {
    Kind kind;
    int first, count;  // its segments (kPolygon, kEdges)
    Vec2 centre;       // kCircle
    double radius = 0.0;
    double height;
    int obstacle;
    Vec2 lo, hi;  // bounding box
  };
  struct Segment {
    Vec2 a, b;
    Vec2 outward;     // polygon edges: the outward normal; edges: zero (seen from both sides)
    double inv_len2;  // 1 / |b - a|^2, 0 for a point
    double height;    // its shape's, beside the data a ray cast reads
    int shape;
  };
  void AddFixture(const b2Shape& shape, Tag tag);
  void BuildGrid();
  ObstaclePoint Nearest(const Shape& s, Vec2 p) const;
  // The squared distance from p to the shape's bounding box (0 inside it).
  static double BoxDistance2(const Shape& s, Vec2 p);
  // Ray parameter of the item's entry, +inf if missed; item >= 0 a segment, < 0 circle ~item.
  double Enter(int item, Vec2 o, Vec2 d) const;

  std::vector<Shape> shapes_;
  std::vector<Segment> segments_;
  Vec2 origin_;
  double cell_ = 0.5;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // [cell] first slot of items_, one more at the end
  std::vector<int> items_;            // segment index, or ~shape for a circle
};

}  // namespace dsloc
