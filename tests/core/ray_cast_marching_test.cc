#include "core/ray_cast_marching.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/laser_scan.h"
#include "core/ray_cast_exact.h"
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

}  // namespace
}  // namespace dsloc
