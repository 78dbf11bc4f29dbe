// Angle wrapping into [-pi, pi), SE(2) composition undone by its inverse, and point transforms.
// Source: core/common/pose2.h.
#include "core/common/pose2.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(NormalizeAngle, WrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(NormalizeAngle(2 * kPi + 0.25), 0.25, 1e-12);
}

TEST(Pose2, ComposeThenInverseIsIdentity) {
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 b{0.3, 0.4, -2.0};
  EXPECT_THAT(a.Inverse() * (a * b), PoseNear(b, 1e-12, 1e-12));
  EXPECT_THAT(Between(a, a * b), PoseNear(b, 1e-12, 1e-12));
}

TEST(Pose2, TransformsPointsIntoParentFrame) {
  const Pose2 robot{2.0, 1.0, kPi / 2};
  const Vec2 moved = robot * Vec2{1.0, 0.0};
  EXPECT_THAT(moved, VecNear(Vec2{2.0, 2.0}, 1e-12));
}

}  // namespace
}  // namespace dsloc
