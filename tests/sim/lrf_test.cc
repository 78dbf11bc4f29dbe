// The simulated LRF: beam order and ranges, mounts, what it sees and not, noise and dropout rates.
// Source: sim/lrf.h.
#include "sim/lrf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

LaserMount Ideal(double range_max = 30.0) {
  LaserMount m;
  m.pose = {};
  m.height = 0.3;
  m.fov = kPi;
  m.beams = 181;
  m.range_min = 0.02;
  m.range_max = range_max;
  m.noise_sd = 0.0;
  return m;
}

TEST(Lrf, LaserScanSemanticsAndBeamOrder) {
  PhysicsWorld world(testing_worlds::Room());
  Lrf lrf(Ideal(), Rng(1));
  const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, nullptr);
  EXPECT_DOUBLE_EQ(s.scan.angle_min, -kPi / 2);
  EXPECT_NEAR(s.scan.angle_increment, kPi / 180, 1e-15);
  ASSERT_EQ(s.scan.ranges.size(), 181u);
  // Beam 0 points right (-90 deg), beam 90 ahead, beam 180 left: all walls 4.9 m away.
  EXPECT_NEAR(s.scan.ranges[0], 4.9, 1e-5);
  EXPECT_NEAR(s.scan.ranges[90], 4.9, 1e-5);
  EXPECT_NEAR(s.scan.ranges[180], 4.9, 1e-5);
  // 45 deg to the left: the ray meets the corner region, 4.9 / cos 45.
  EXPECT_NEAR(s.scan.ranges[135], 4.9 * std::sqrt(2.0), 1e-4);
  // 30 deg: the right-hand wall at x = 9.9, range 4.9 / cos 30.
  EXPECT_NEAR(s.scan.ranges[120], 4.9 / std::cos(kPi / 6), 1e-4);
  EXPECT_EQ(s.stats.returns, 181);
}

TEST(Lrf, RotatedAndOffsetMount) {
  PhysicsWorld world(testing_worlds::Room());
  LaserMount m = Ideal();
  m.pose = {0.5, 0.0, kPi};  // rear-facing laser 0.5 m ahead of the base
  Lrf lrf(m, Rng(1));
  const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, kPi / 2}, nullptr);
  // Base faces +y; the laser sits at (5, 5.5) and looks towards -y: 5.4 m to the wall.
  EXPECT_NEAR(s.scan.ranges[90], 5.4, 1e-5);
}

TEST(Lrf, SeesCirclesAndPedestriansButNotItsOwnBody) {
  WorldDescription w = testing_worlds::Room();
  w.circles.push_back({{7.0, 5.0}, 0.5, 2.0});
  PhysicsWorld world(w);
  b2Body* self = world.CreateCircleBody({5.0, 5.0}, 0.4, 50, {BodyKind::kRobot, 0, 1.0});
  world.CreateCircleBody({5.0, 7.0}, 0.3, 70, {BodyKind::kPedestrian, 3, 1.7});
  Lrf lrf(Ideal(), Rng(1));
  const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, self);
  EXPECT_NEAR(s.scan.ranges[90], 1.5, 1e-5);   // circle surface at x = 6.5
  EXPECT_NEAR(s.scan.ranges[180], 1.7, 1e-5);  // pedestrian surface at y = 6.7
  EXPECT_GT(s.stats.pedestrian_hits, 5);
  // The circle subtends asin(0.5 / 2) = 14.5 deg on each side of beam 90.
  const double a = 14 * kPi / 180;
  const double chord = 2.0 * std::cos(a) - std::sqrt(0.25 - std::pow(2.0 * std::sin(a), 2));
  EXPECT_NEAR(s.scan.ranges[90 + 14], chord, 1e-4);
  EXPECT_NEAR(s.scan.ranges[90 + 16], 4.9 / std::cos(16 * kPi / 180), 1e-4);
}

TEST(Lrf, NoReturnBeyondRangeIsInfinity) {
  PhysicsWorld world(testing_worlds::Room());
  Lrf lrf(Ideal(3.0), Rng(1));
  const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, nullptr);
  for (double r : s.scan.ranges) EXPECT_TRUE(std::isinf(r) && r > 0);
  EXPECT_EQ(s.stats.returns, 0);
  EXPECT_FALSE(s.scan.IsValid(0));
}

TEST(Lrf, ObstaclesBelowTheBeamAreInvisible) {
  WorldDescription w = testing_worlds::Room();
  w.boxes.push_back({{7.0, 5.0}, {0.4, 0.4}, 0.0, 0.2});  // 20 cm tall: under a 30 cm beam
  w.boxes.push_back({{5.0, 7.0}, {0.4, 0.4}, 0.0, 1.0});
  PhysicsWorld world(w);
  Lrf lrf(Ideal(), Rng(1));
  const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, nullptr);
  EXPECT_NEAR(s.scan.ranges[90], 4.9, 1e-5);
  EXPECT_NEAR(s.scan.ranges[180], 1.8, 1e-5);
}

TEST(Lrf, GaussianNoiseStatistics) {
  PhysicsWorld world(testing_worlds::Room());
  LaserMount m = Ideal();
  m.noise_sd = 0.02;
  Lrf lrf(m, Rng::Stream(5, "lrf"));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, nullptr);
    for (int b : {0, 90, 180}) {
      const double e = s.scan.ranges[static_cast<std::size_t>(b)] - 4.9;
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.02, 0.0015);
}

TEST(Lrf, DropoutRate) {
  PhysicsWorld world(testing_worlds::Room());
  LaserMount m = Ideal();
  m.dropout = 0.1;
  Lrf lrf(m, Rng(9));
  int dropped = 0, total = 0;
  for (int k = 0; k < 100; ++k) {
    const SimulatedScan s = lrf.Scan(world, {5.0, 5.0, 0.0}, nullptr);
    dropped += s.stats.beams - s.stats.returns;
    total += s.stats.beams;
  }
  EXPECT_NEAR(static_cast<double>(dropped) / total, 0.1, 0.01);
}

}  // namespace
}  // namespace dsloc
