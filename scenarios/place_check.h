// Where a scenario may place walkers and the robot: inside the world's bounds, clear of its walls.
// Source: dsloc scenario schema (scenarios/README.md); sim/physics_world.h (static geometry).
#pragma once

#include <algorithm>
#include <string>

#include "core/io/yaml_map.h"
#include "sim/physics_world.h"
#include "sim/simulation.h"
#include "sim/trace_format.h"

namespace dsloc {

// Where walkers and the robot may be: inside the static geometry's bounds and clear of it.
class PlaceCheck {
 public:
  // The bounds: the static geometry's, grown by a bitmap's extent (a free bitmap has none).
  explicit PlaceCheck(const SimConfig& c)
      : world_(c.world, c.bitmap), bounds_(world_.StaticBounds()) {
    if (c.bitmap) {
      const OccupancyGrid& g = *c.bitmap;
      const Vec2 lo{g.origin().x, g.origin().y};
      const Vec2 hi = lo + Vec2{g.width() * g.resolution(), g.height() * g.resolution()};
      bounds_.min = {std::min(bounds_.min.x, lo.x), std::min(bounds_.min.y, lo.y)};
      bounds_.max = {std::max(bounds_.max.x, hi.x), std::max(bounds_.max.y, hi.y)};
    }
  }
  // Empty when a disc of `radius` at p lies inside the bounds and overlaps no static geometry
  // (radius 0: the point itself is not inside an obstacle); else what was expected.
  std::string OutsideProblem(Vec2 p) const {
    if (p.x < bounds_.min.x || p.y < bounds_.min.y || p.x > bounds_.max.x || p.y > bounds_.max.y) {
      return "a point inside the world (x in [" + FormatFixed(bounds_.min.x, 2) + ", " +
             FormatFixed(bounds_.max.x, 2) + "], y in [" + FormatFixed(bounds_.min.y, 2) + ", " +
             FormatFixed(bounds_.max.y, 2) + "])";
    }
    return "";
  }
  std::string Problem(Vec2 p, double radius) const {
    const std::string outside = OutsideProblem(p);
    if (!outside.empty()) return outside;
    const auto near = world_.NearbyStatic(p, std::max(radius, 1e-3));
    const double limit = radius > 0.0 ? radius : 1e-9;
    if (!near.empty() && near.front().distance < limit) {
      return radius > 0.0 ? "a place at least " + FormatFixed(radius, 2) +
                                " m from walls and obstacles (the body's radius; the nearest is " +
                                FormatFixed(near.front().distance, 2) + " m away)"
                          : "a point outside walls and obstacles";
    }
    return "";
  }
  void Require(const YamlMap& m, const std::string& key, Vec2 p, double radius) const {
    const std::string problem = Problem(p, radius);
    if (!problem.empty()) {
      m.Fail(key, problem + "; (" + FormatFixed(p.x, 2) + ", " + FormatFixed(p.y, 2) + ") is not");
    }
  }

 private:
  PhysicsWorld world_;
  Bounds bounds_;
};

}  // namespace dsloc
