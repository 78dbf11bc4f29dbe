// Free distance ahead; the random explorer drives in the open, turns when blocked, repeats by seed.
// Source: core/planning/random_explorer.h, core/planning/free_space.h.
#include "core/planning/random_explorer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/planning/free_space.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// A 181-beam scan of a wall `d` metres ahead (perpendicular) and nothing else within 8 m.
LaserScan WallAhead(double d) {
  LaserScan s{-kPi / 2, kPi / 180, 0.02, 8.0, {}};
  for (int i = 0; i < 181; ++i) {
    const double a = s.BeamAngle(static_cast<std::size_t>(i));
    const double r = std::cos(a) > 1e-6 ? d / std::cos(a) : kNoReturn;
    s.ranges.push_back(r <= 8.0 ? r : kNoReturn);
  }
  return s;
}

TEST(FreeSpace, DistanceToAWallAhead) {
  EXPECT_NEAR(FreeDistanceAhead(WallAhead(3.0), {}, 0.4), 2.6, 1e-9);
  EXPECT_NEAR(FreeDistanceAhead(WallAhead(3.0), {0.2, 0, 0}, 0.4), 2.8, 1e-9);
}

TEST(RandomExplorer, DrivesOnInTheOpenAndTurnsAwayFromWalls) {
  RandomExplorer e({}, Rng(1));
  const Twist open = e.Command(WallAhead(7.9), {}, 0.0);
  EXPECT_GT(open.vx, 0.0);
  EXPECT_EQ(open.w, 0.0);
  const Twist blocked = e.Command(WallAhead(0.8), {}, 0.1);
  EXPECT_EQ(blocked.vx, 0.0);
  EXPECT_NE(blocked.w, 0.0);
}

TEST(RandomExplorer, NeverDrivesForwardWhileBlocked) {
  RandomExplorer e({}, Rng(3));
  e.Command(WallAhead(7.9), {}, 0.0);
  for (int i = 1; i < 200; ++i) {
    const Twist t = e.Command(WallAhead(0.7), {}, 0.1 * i);  // the wall never goes away
    EXPECT_EQ(t.vx, 0.0) << "at " << 0.1 * i << " s";
    EXPECT_NE(t.w, 0.0);
  }
}

TEST(RandomExplorer, SameSeedSameCommands) {
  RandomExplorer a({}, Rng(5)), b({}, Rng(5));
  for (int i = 0; i < 200; ++i) {
    const LaserScan s = WallAhead(i % 37 == 0 ? 0.7 : 6.0);
    const Twist ta = a.Command(s, {}, 0.1 * i), tb = b.Command(s, {}, 0.1 * i);
    EXPECT_EQ(ta, tb);
  }
}

}  // namespace
}  // namespace dsloc
