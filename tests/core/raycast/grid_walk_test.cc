// Tests of the ray casters' private grid walk (DDA) and occupancy mask.
// Source: core/raycast/internal/grid_walk.h, core/raycast/occupancy_mask.h.
#include "core/raycast/internal/grid_walk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/raycast/occupancy_mask.h"

namespace dsloc::raycast_internal {
namespace {

TEST(GridWalk, VisitsTheCellsAlongTheRayWithTheirEntryParameters) {
  // From (0.5, 0.4) towards (2, 1) / |(2, 1)|: x boundaries at t = (0.5 + k) / dx, y
  // boundaries at t = (0.6 + k) / dy.
  const Vec2 d{2.0 / std::sqrt(5.0), 1.0 / std::sqrt(5.0)};
  GridWalk w({0.5, 0.4}, d, 0.0, 0, 0);
  EXPECT_TRUE(w.Step());  // x = 1 at t = 0.5 / dx ~ 0.559
  EXPECT_EQ(w.ix(), 1);
  EXPECT_EQ(w.iy(), 0);
  EXPECT_NEAR(w.t(), 0.5 / d.x, 1e-15);
  EXPECT_FALSE(w.Step());  // y = 1 at t = 0.6 / dy ~ 1.342, before x = 2 at 1.5 / dx ~ 1.677
  EXPECT_EQ(w.iy(), 1);
  EXPECT_NEAR(w.t(), 0.6 / d.y, 1e-12);
  EXPECT_TRUE(w.Step());
  EXPECT_EQ(w.ix(), 2);
  EXPECT_NEAR(w.t(), 1.5 / d.x, 1e-12);
}

TEST(GridWalk, AxisAlignedAndNegativeDirections) {
  GridWalk left({3.5, 2.5}, {-1.0, 0.0}, 1.0, 3, 2);  // starts at parameter 1
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(left.Step());
    EXPECT_EQ(left.ix(), 3 - k);
    EXPECT_EQ(left.iy(), 2);
    EXPECT_DOUBLE_EQ(left.t(), 1.0 + 0.5 + (k - 1));
  }
  EXPECT_EQ(left.step_x(), -1);
  GridWalk down({0.5, 0.5}, {0.0, -1.0}, 0.0, 0, 0);
  EXPECT_FALSE(down.Step());
  EXPECT_EQ(down.iy(), -1);
  EXPECT_DOUBLE_EQ(down.t(), 0.5);
}

TEST(GridWalk, OnATieTheYBoundaryIsCrossedFirst) {
  const double s = std::sqrt(0.5);
  GridWalk w({0.5, 0.5}, {s, s}, 0.0, 0, 0);  // both boundaries at t = 0.5 / s
  EXPECT_FALSE(w.Step());
  EXPECT_EQ(w.ix(), 0);
  EXPECT_EQ(w.iy(), 1);
  EXPECT_TRUE(w.Step());
  EXPECT_EQ(w.ix(), 1);
  EXPECT_EQ(w.iy(), 1);
}

TEST(OccupancyMask, OccupiedCellsOnlyAndEmptyOutside) {
  OccupancyGrid g(4, 3, 0.5, {}, Cell::kFree);
  g.Set({1, 2}, Cell::kOccupied);
  g.Set({2, 0}, Cell::kUnknown);
  const OccupancyMask m(g);
  EXPECT_EQ(m.width(), 4);
  EXPECT_EQ(m.height(), 3);
  EXPECT_TRUE(m.At(1, 2));
  EXPECT_FALSE(m.At(2, 0));  // unknown is transparent
  EXPECT_FALSE(m.At(0, 0));
  EXPECT_TRUE(m.Inside(3, 2));
  EXPECT_FALSE(m.Inside(4, 0));
  EXPECT_FALSE(m.Inside(-1, 0));
  EXPECT_FALSE(m.Occupied(1, 3));
  EXPECT_TRUE(m.Occupied(1, 2));
  EXPECT_EQ(m.MemoryBytes(), 15u);  // 12 cells and the 3 bytes of load padding
}

}  // namespace
}  // namespace dsloc::raycast_internal
