// Discs in view: a beam's nearest disc equals Box2D's ray cast; low, far, enclosing discs ignored.
// Source: sim/discs_in_view.h.
#include "sim/discs_in_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/random.h"
#include "sim/physics_world.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// The same people as Box2D circle bodies in an empty world: the reference the discs replace.
double Box2DRange(const PhysicsWorld& world, Vec2 origin, double angle, double max_range) {
  return world.RayCast(origin, angle, max_range, 0.3, nullptr).range;
}

// Random people around a laser, cast over a full circle and over 180 degrees starting at every
// heading: each beam's nearest disc agrees with Box2D's ray cast against circle fixtures (floats).
TEST(DiscsInView, AgreesWithBox2DCirclesOnEveryBeam) {
  WorldDescription empty;
  empty.name = "empty";
  Rng rng(7);
  for (int scene = 0; scene < 20; ++scene) {
    PhysicsWorld world(empty);
    std::vector<PedestrianDisc> people;
    for (int i = 0; i < 30; ++i) {
      const Vec2 c{rng.Uniform(-8.0, 8.0), rng.Uniform(-8.0, 8.0)};
      const double r = rng.Uniform(0.25, 0.35);
      if (c.Norm() < r + 0.05) continue;  // not on the laser
      people.push_back({c, r, 1.7, i});
      world.CreateCircleBody(c, r, 70.0, {BodyKind::kPedestrian, i, 1.7});
    }
    const Pose2 laser{0.0, 0.0, rng.Uniform(-kPi, kPi)};
    for (const auto& [fov, beams] : {std::pair{2.0 * kPi, 360}, std::pair{kPi, 181}}) {
      const double inc = fov / (fov > 6.0 ? beams : beams - 1);
      DiscsInView view;
      view.Build(people, laser, 0.3, 6.0, -fov / 2.0, inc, beams);
      int hits = 0;
      for (int k = 0; k < beams; ++k) {
        const double angle = laser.theta - fov / 2.0 + k * inc;
        const double expected = Box2DRange(world, laser.Translation(), angle, 6.0);
        const DiscHit got = view.Nearest(k, {std::cos(angle), std::sin(angle)});
        if (std::isinf(expected)) {
          EXPECT_FALSE(got.range <= 6.0) << "scene " << scene << " beam " << k;
        } else {
          ++hits;
          // Box2D works in floats: a grazing beam's range differs by up to a few 1e-4 m.
          EXPECT_NEAR(got.range, expected, 2e-3) << "scene " << scene << " beam " << k;
        }
      }
      EXPECT_GT(hits, 0);
    }
  }
}

TEST(DiscsInView, IgnoresDiscsBelowTheLaserOutOfReachOrAroundIt) {
  const std::vector<PedestrianDisc> people = {
      {{2.0, 0.0}, 0.3, 0.2, 1},   // lower than the laser
      {{9.0, 0.0}, 0.3, 1.7, 2},   // beyond the range
      {{0.1, 0.0}, 0.3, 1.7, 3},   // the laser stands inside it
      {{0.0, 3.0}, 0.3, 1.7, 4}};  // straight left
  DiscsInView view;
  view.Build(people, {0.0, 0.0, 0.0}, 0.3, 8.0, -kPi / 2, kPi / 180, 181);
  EXPECT_TRUE(std::isinf(view.Nearest(90, {1.0, 0.0}).range));  // ahead: only the hidden three
  const DiscHit left = view.Nearest(180, {0.0, 1.0});
  EXPECT_NEAR(left.range, 2.7, 1e-12);
  EXPECT_EQ(left.id, 4);
}

}  // namespace
}  // namespace dsloc
