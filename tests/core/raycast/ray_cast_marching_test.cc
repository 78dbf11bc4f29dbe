// The marching ray caster: ranges within a cell, error against the exact caster, batch = Range().
// Source: core/raycast/ray_cast_marching.h.
#include "core/raycast/ray_cast_marching.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/common/laser_scan.h"
#include "core/raycast/ray_cast_exact.h"
#include "tests/support/range_error.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

TEST(MarchingRayCaster, AxisAlignedRangesWithinOneCell) {
  const OccupancyGrid g = EmptyRoom(4.0, 3.0, 0.1);
  const MarchingRayCaster c(g);
  EXPECT_NEAR(c.Range({1.0, 1.5}, 0.0, 25.0), 3.0, 0.1);
  EXPECT_NEAR(c.Range({1.0, 1.5}, std::numbers::pi, 25.0), 1.0, 0.1 + 1e-9);  // one-cell overshoot
  EXPECT_EQ(c.Range({1.0, 1.5}, 0.0, 2.5), kNoReturn);
  EXPECT_EQ(c.Range({-0.05, 1.5}, 0.0, 25.0), 0.0);
  EXPECT_EQ(c.Range({-5.0, 1.5}, std::numbers::pi, 25.0), kNoReturn);
}

// The baseline's documented error: p99 about one cell (0.05 m) against the exact method.
TEST(MarchingRayCaster, ErrorAgainstExactOnRandomHallPoses) {
  const OccupancyGrid g = SyntheticHall();
  const RangeErrorStats s = CompareCasters(MarchingRayCaster(g), ExactRayCaster(g),
                                           RandomFreePoses(g, 150, 3), PaperFan());
  RecordProperty("p99_m", std::to_string(s.p99));
  EXPECT_LE(s.p50, 0.05);
  EXPECT_LE(s.p99, 0.15) << "mean " << s.mean << " max " << s.max;
}

// ScanBatch rotates precomputed beam directions instead of one cos/sin per beam and marches rays
// interleaved; every range still equals Range() of the beam bit for bit.
TEST(MarchingRayCaster, ScanBatchEqualsRangeOfEveryBeam) {
  const OccupancyGrid g = SyntheticHall();
  const MarchingRayCaster c(g);
  std::vector<Pose2> poses = RandomFreePoses(g, 300, 5);
  poses.push_back({-2.0, 3.0, 0.3});  // outside the grid, looking in
  poses.push_back({3.0, -1.0, 2.0});  // outside, looking away
  BeamFan fan = PaperFan();
  fan.max_range = 6.0;  // many beams without a hit
  const std::vector<double> batch = c.ScanBatch(poses, fan);
  ASSERT_EQ(batch.size(), poses.size() * static_cast<std::size_t>(fan.count));
  int mismatches = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (int j = 0; j < fan.count; ++j) {
      const double a =
          poses[i].theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
      const double r = c.Range(poses[i].Translation(), a, fan.max_range);
      const double b = batch[i * static_cast<std::size_t>(fan.count) + static_cast<std::size_t>(j)];
      if (!(r == b)) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(c.Scan(poses[0], fan), std::vector<double>(batch.begin(), batch.begin() + fan.count));
}

}  // namespace
}  // namespace dsloc
