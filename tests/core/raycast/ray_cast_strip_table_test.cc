// Strip-table ray caster: hand-computed ranges, edge cases, yaw, batch = Range(), error vs exact.
// Source: core/raycast/ray_cast_strip_table.h.
#include "core/raycast/ray_cast_strip_table.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "core/common/laser_scan.h"
#include "core/raycast/ray_cast_exact.h"
#include "tests/support/range_error.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(StripTableRayCaster, HandComputedRoomGeometry) {
  const StripTableRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_NEAR(c.Range({1.0, 1.5}, 0.0, 25.0), 3.0, 1e-5);
  EXPECT_NEAR(c.Range({1.0, 1.5}, kPi, 25.0), 1.0, 1e-5);
  EXPECT_NEAR(c.Range({1.0, 1.5}, -kPi / 2, 25.0), 1.5, 1e-5);
  // Into a corner: the strip offset (<= h/2 cells) moves the hit along the walls.
  EXPECT_NEAR(c.Range({1.0, 1.0}, kPi / 4, 25.0), 2.0 * std::sqrt(2.0), 0.05);
}

TEST(StripTableRayCaster, MaxRangeInsideWallAndOutsideMap) {
  const StripTableRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_EQ(c.Range({1.0, 1.5}, 0.0, 2.5), kNoReturn);
  EXPECT_EQ(c.Range({-0.05, 1.5}, 0.0, 25.0), 0.0);
  EXPECT_EQ(c.Range({-0.05, 1.5}, kPi, 25.0), 0.0);
  EXPECT_NEAR(c.Range({-5.0, 1.5}, 0.0, 25.0), 4.9, 1e-5);
  EXPECT_EQ(c.Range({-5.0, 1.5}, kPi, 25.0), kNoReturn);
  EXPECT_EQ(c.Range({-5.0, 50.0}, 0.0, 25.0), kNoReturn);  // strip outside the grid footprint
  const StripTableRayCaster empty(OccupancyGrid(20, 20, 0.1, Pose2{}, Cell::kFree));
  EXPECT_EQ(empty.Range({1.0, 1.0}, 0.3, 25.0), kNoReturn);
}

TEST(StripTableRayCaster, AnglesWrapAndGridYawIsHonoured) {
  OccupancyGrid g(10, 10, 1.0, Pose2{2.0, 1.0, kPi / 2}, Cell::kFree);
  g.Set({7, 2}, Cell::kOccupied);
  const StripTableRayCaster c(g);
  const Vec2 origin = g.LocalToWorld({0.5, 2.5});
  EXPECT_NEAR(c.Range(origin, kPi / 2, 25.0), 6.5, 1e-5);
  EXPECT_NEAR(c.Range(origin, kPi / 2 + 4 * kPi, 25.0), 6.5, 1e-5);
  EXPECT_NEAR(c.Range(origin, kPi / 2 - 6 * kPi, 25.0), 6.5, 1e-5);
}

TEST(StripTableRayCaster, BatchEqualsSingleRays) {
  const OccupancyGrid g = SyntheticHall();
  const StripTableRayCaster c(g, {256, 1.0});
  const std::vector<Pose2> poses = RandomFreePoses(g, 40, 5);
  const BeamFan fan = PaperFan();
  const std::vector<double> batch = c.ScanBatch(poses, fan);
  ASSERT_EQ(batch.size(), poses.size() * 181);
  // Against Range() of each beam's summed angle (Scan() is ScanBatch() of one pose).
  int differ = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (std::size_t j = 0; j < 181; ++j) {
      const double a =
          poses[i].theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
      const double one = c.Range(poses[i].Translation(), a, fan.max_range);
      differ += batch[i * 181 + j] == one ? 0 : 1;
    }
  }
  std::printf("strip_table batch vs Range(): %d of %zu beams differ\n", differ, poses.size() * 181);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(c.Scan(poses[0], fan), std::vector<double>(batch.begin(), batch.begin() + 181));
}

// The bar for a fast method: p99 absolute error <= 0.10 m against the exact method
// on random free poses of the hall with the paper's 181-beam, 25 m fan.
TEST(StripTableRayCaster, ErrorAgainstExactOnRandomHallPoses) {
  const OccupancyGrid g = SyntheticHall();
  const RangeErrorStats s = CompareCasters(StripTableRayCaster(g), ExactRayCaster(g),
                                           RandomFreePoses(g, 200, 11), PaperFan());
  RecordProperty("p99_m", std::to_string(s.p99));
  EXPECT_LE(s.p50, 0.02) << "mean " << s.mean;
  EXPECT_LE(s.p99, 0.10) << "mean " << s.mean << " max " << s.max;
}

}  // namespace
}  // namespace dsloc
