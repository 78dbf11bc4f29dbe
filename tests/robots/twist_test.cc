// LimitTwist respects acceleration and speed limits and keeps a holonomic velocity's direction.
// Source: robots/twist.h.
#include "robots/twist.h"

#include <gtest/gtest.h>

namespace dsloc {
namespace {

TEST(LimitTwist, RespectsAccelerationAndSpeedLimits) {
  const VelocityLimits lim{1.0, 1.0, 0.5, 2.0};
  Twist t{};
  t = LimitTwist(t, {5.0, 0.0, 5.0}, lim, 0.1);
  EXPECT_NEAR(t.vx, 0.05, 1e-12);
  EXPECT_NEAR(t.w, 0.2, 1e-12);
  for (int i = 0; i < 100; ++i) t = LimitTwist(t, {5.0, 0.0, 5.0}, lim, 0.1);
  EXPECT_NEAR(t.vx, 1.0, 1e-12);
  EXPECT_NEAR(t.w, 1.0, 1e-12);
}

TEST(LimitTwist, KeepsDirectionOfHolonomicVelocity) {
  const VelocityLimits lim{1.0, 1.0, 10.0, 10.0};
  const Twist t = LimitTwist({}, {3.0, 4.0, 0.0}, lim, 1.0);
  EXPECT_NEAR(t.vx, 0.6, 1e-12);
  EXPECT_NEAR(t.vy, 0.8, 1e-12);
}

}  // namespace
}  // namespace dsloc
