// Static geometry: ray casts equal Box2D's, edges seen both ways, a point per element, a size cap.
// Source: sim/static_geometry.h.
#include "sim/static_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/random.h"
#include "core/io/input_error.h"
#include "core/map/occupancy_grid.h"
#include "sim/physics_world.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// Box2D's own ray cast over the static fixtures a laser at z sees: the reference.
double Box2DRange(const PhysicsWorld& w, Vec2 o, double angle, double max_range, double z) {
  struct Closest : b2RayCastCallback {
    double z;
    float best = 2.0f;
    float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
      if (!(z < PhysicsWorld::TagOf(f).height)) return -1.0f;
      best = std::min(best, fraction);
      return fraction;
    }
  } cb;
  cb.z = z;
  const Vec2 end = o + max_range * Vec2{std::cos(angle), std::sin(angle)};
  w.world().RayCast(&cb, {static_cast<float>(o.x), static_cast<float>(o.y)},
                    {static_cast<float>(end.x), static_cast<float>(end.y)});
  return cb.best <= 1.0f ? cb.best * max_range : std::numeric_limits<double>::infinity();
}

// A room with every kind of element: a wall with an open and a closed door, rotated boxes of two
// heights, pillars, a polygon and an arc.
WorldDescription Furnished() {
  WorldDescription w = testing_worlds::Room();
  w.walls[0].doors = {{3.0, 1.0, true}, {7.0, 1.0, false}};
  w.boxes = {{{3.0, 3.0}, {1.0, 0.4}, 0.5, 1.0}, {{7.0, 6.0}, {0.5, 2.0}, -0.3, 0.2}};
  w.circles = {{{5.0, 8.0}, 0.3, 2.0}, {{2.0, 7.0}, 0.2, 0.25}};
  w.polygons = {{{{8.0, 2.0}, {9.0, 2.5}, {8.2, 3.5}}, 1.0}};
  w.arcs = {{{5.0, 5.0}, 1.5, 0.2, 2.5, 0.1, 1.5}};
  return w;
}

// Random rays from free and occupied places, at a height that sees everything and one that sees
// only the tall elements: the same first hit as Box2D (which works in floats), hit for hit.
TEST(StaticGeometry, RayCastsAgreeWithBox2D) {
  const PhysicsWorld world(Furnished());
  Rng rng(11);
  int hits = 0, grazing = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 o{rng.Uniform(-0.5, 10.5), rng.Uniform(-0.5, 10.5)};
    const double angle = rng.Uniform(-kPi, kPi), z = i % 2 == 0 ? 0.1 : 0.5;
    const double expected = Box2DRange(world, o, angle, 8.0, z);
    const double got = world.RayCast(o, angle, 8.0, z, nullptr).range;
    if (std::isinf(expected) != std::isinf(got)) {
      ++grazing;  // a ray through a vertex or along an edge: float and double may disagree
      continue;
    }
    if (std::isinf(expected)) continue;
    ++hits;
    EXPECT_NEAR(got, expected, 2e-4) << "ray " << i << " from " << o.x << ", " << o.y;
  }
  EXPECT_GT(hits, 15000);
  EXPECT_LE(grazing, 5);
}

// An edge (from a bitmap) is seen from both sides; a polygon and a circle only from outside.
TEST(StaticGeometry, EdgesFromBothSidesSolidsFromOutside) {
  OccupancyGrid grid(4, 4, 1.0, {0.0, 0.0, 0.0}, Cell::kFree);
  grid.Set({1, 1}, Cell::kOccupied);
  WorldDescription w;
  w.name = "edges";
  w.boxes = {{{8.0, 1.5}, {2.0, 2.0}, 0.0, 1.0}};
  const PhysicsWorld world(w, grid);
  EXPECT_NEAR(world.RayCast({0.5, 1.5}, 0.0, 5.0, 0.3, nullptr).range, 0.5, 1e-12);
  EXPECT_NEAR(world.RayCast({1.5, 1.5}, 0.0, 5.0, 0.3, nullptr).range, 0.5, 1e-12);  // inside
  EXPECT_NEAR(world.RayCast({5.0, 1.5}, 0.0, 5.0, 0.3, nullptr).range, 2.0, 1e-6);
  EXPECT_TRUE(std::isinf(world.RayCast({8.0, 1.5}, 0.0, 5.0, 0.3, nullptr).range));
}

// One point per element: the arc's twenty-odd pieces give one nearest point, the two pillars two.
TEST(StaticGeometry, OneNearestPointPerElement) {
  WorldDescription w;
  w.name = "pieces";
  w.arcs = {{{0.0, 0.0}, 1.0, kPi, 2.0 * kPi, 0.1, 1.5}};  // the lower half, 1 m round (0, 0)
  w.circles = {{{0.0, 2.0}, 0.2, 2.0}, {{0.6, 2.0}, 0.2, 2.0}};
  const PhysicsWorld world(w);
  const auto near = world.NearbyStatic({0.0, 0.0}, 2.0);
  ASSERT_EQ(near.size(), 3u);
  EXPECT_NEAR(near[0].distance, 0.95, 0.01);  // the arc's inner face
  EXPECT_NEAR(near[1].distance, 1.8, 1e-6);
  EXPECT_NEAR(near[2].distance, std::sqrt(0.36 + 4.0) - 0.2, 1e-6);
}

// The grid's size is capped: long slanted walls across kilometres are refused, by name.
TEST(StaticGeometry, RefusesAWorldBeyondTheGridCap) {
  WorldDescription w;
  w.name = "huge";
  for (int i = 0; i < 3; ++i) {
    w.walls.push_back({{0.0, 100.0 * i}, {9000.0, 9000.0 + 100.0 * i}, 0.2, 2.5, {}});
  }
  try {
    const PhysicsWorld world(w);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world 'huge'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grid entries"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dsloc
