// Making way: the side with more room is chosen, a tie keeps right, no room gives none.
// Source: core/planning/side_step.h.
#include "core/planning/side_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// A 181-beam scan (laser at the robot's centre, looking along x) between two walls parallel to
// x, `left` metres to the left and `right` metres to the right.
LaserScan BetweenWalls(double left, double right) {
  LaserScan s{-kPi / 2, kPi / 180, 0.02, 8.0, {}};
  for (int i = 0; i < 181; ++i) {
    const double sine = std::sin(s.BeamAngle(static_cast<std::size_t>(i)));
    double r = kNoReturn;
    if (sine > 1e-6) r = left / sine;
    if (sine < -1e-6) r = -right / sine;
    s.ranges.push_back(r <= 8.0 ? r : kNoReturn);
  }
  return s;
}

TEST(ChooseSideStep, StepsToTheSideWithMoreRoom) {
  const std::optional<SideStep> s = ChooseSideStep(BetweenWalls(0.6, 1.0), {}, 0.0, 0.3, 0.1);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->direction, -kPi / 2, 1e-12);
  EXPECT_NEAR(s->free, 0.7, 1e-9);
  const std::optional<SideStep> l = ChooseSideStep(BetweenWalls(1.0, 0.6), {}, 0.0, 0.3, 0.1);
  ASSERT_TRUE(l.has_value());
  EXPECT_NEAR(l->direction, kPi / 2, 1e-12);
  EXPECT_NEAR(l->free, 0.7, 1e-9);
}

TEST(ChooseSideStep, TravelDirectionTurnsTheSides) {
  // Travelling backwards (pi): the walls' left is the travel's right.
  const std::optional<SideStep> s = ChooseSideStep(BetweenWalls(1.0, 0.6), {}, kPi, 0.3, 0.1);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->direction, kPi / 2, 1e-12);
}

TEST(ChooseSideStep, ATieKeepsRight) {
  const std::optional<SideStep> s = ChooseSideStep(BetweenWalls(0.8, 0.8), {}, 0.0, 0.3, 0.1);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->direction, -kPi / 2, 1e-12);
}

TEST(ChooseSideStep, NoneWithoutRoomOnEitherSide) {
  EXPECT_FALSE(ChooseSideStep(BetweenWalls(0.35, 0.38), {}, 0.0, 0.3, 0.1).has_value());
}

}  // namespace
}  // namespace dsloc
