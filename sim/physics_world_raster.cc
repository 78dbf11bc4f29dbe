// The world's static geometry rasterised into an occupancy grid (the truth maps compare with).
// Source: sim/physics_world.h (Rasterize); Box2D 2.4 QueryAABB.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/physics_world.h"

namespace dsloc {
namespace {

b2Vec2 B2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }

}  // namespace

OccupancyGrid PhysicsWorld::Rasterize(double resolution, double margin) const {
  const Bounds b = StaticBounds();
  const Pose2 origin{b.min.x - margin, b.min.y - margin, 0.0};
  const double wd = std::ceil((b.max.x - b.min.x + 2 * margin) / resolution);
  const double hd = std::ceil((b.max.y - b.min.y + 2 * margin) / resolution);
  const std::string too_big = GridSizeProblem(wd, hd);
  if (!too_big.empty()) {
    throw std::invalid_argument("the world rasterised at " + std::to_string(resolution) +
                                " m: " + too_big);
  }
  const int w = static_cast<int>(wd);
  const int h = static_cast<int>(hd);
  OccupancyGrid grid(w, h, resolution, origin, Cell::kFree);
  // A cell is occupied when its centre lies inside (or within half a cell of) static geometry.
  const double half = resolution / 2.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Vec2 c = grid.CellCenter({x, y});
      struct Hit : b2QueryCallback {
        Vec2 p;
        double half;
        bool occupied = false;
        bool ReportFixture(b2Fixture* f) override {
          if (f->GetBody()->GetType() != b2_staticBody) return true;
          const b2Shape::Type t = f->GetShape()->GetType();
          const bool solid = t == b2Shape::e_circle || t == b2Shape::e_polygon;
          const ObstaclePoint o = NearestOnFixture(f, p);
          // Solid shapes: centre inside; outlines (chains): the line passes through the cell.
          if ((solid && o.distance == 0.0) ||
              (std::abs(o.point.x - p.x) <= half && std::abs(o.point.y - p.y) <= half)) {
            occupied = true;
            return false;
          }
          return true;
        }
      } hit;
      hit.p = c;
      hit.half = half;
      b2AABB box;
      box.lowerBound = B2({c.x - half, c.y - half});
      box.upperBound = B2({c.x + half, c.y + half});
      world_.QueryAABB(&hit, box);
      if (hit.occupied) grid.Set({x, y}, Cell::kOccupied);
    }
  }
  return grid;
}

}  // namespace dsloc
