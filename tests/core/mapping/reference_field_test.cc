// Tests of the reference distance field: metric distances, bilinear reads and their gradient.
// Source: core/mapping/reference_field.h; grids built inline.
#include "core/mapping/reference_field.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// A vertical wall one cell thick at cell column 10 (x in [0.5, 0.55) m), 0.05 m cells.
OccupancyGrid Wall() {
  OccupancyGrid g(40, 40, 0.05, {}, Cell::kFree);
  for (int y = 0; y < 40; ++y) g.Set({10, y}, Cell::kOccupied);
  return g;
}

TEST(ReferenceField, DistanceGrowsLinearlyFromTheWallCentreLine) {
  const ReferenceField f(Wall(), 0.5);
  const double centre = 0.525;  // the wall cells' centres
  EXPECT_NEAR(f.At({centre, 1.0}).distance, 0.0, 1e-6);
  EXPECT_NEAR(f.At({centre + 0.12, 1.0}).distance, 0.12, 1e-6);
  EXPECT_NEAR(f.At({centre - 0.07, 1.0}).distance, 0.07, 1e-6);
  EXPECT_THAT(f.At({centre + 0.12, 1.0}).gradient, VecNear(Vec2{1.0, 0.0}, 1e-6));
  EXPECT_THAT(f.At({centre - 0.07, 1.0}).gradient, VecNear(Vec2{-1.0, 0.0}, 1e-6));
}

TEST(ReferenceField, CapsDistancesAlsoOutsideTheWindow) {
  const ReferenceField f(Wall(), 0.2);
  EXPECT_FLOAT_EQ(f.At({1.9, 1.0}).distance, 0.2);
  EXPECT_FLOAT_EQ(f.At({-5.0, 1.0}).distance, 0.2);
  EXPECT_FLOAT_EQ(f.AtCell(100, 3), 0.2);
  EXPECT_FALSE(f.empty());
  EXPECT_TRUE(ReferenceField(OccupancyGrid(4, 4, 0.05, {}, Cell::kFree), 0.2).empty());
}

TEST(ReferenceField, PyramidHoldsTheSmallestDistanceOfEveryBlock) {
  OccupancyGrid g(23, 17, 0.05, {}, Cell::kFree);  // odd sizes: blocks cross every edge
  for (int k = 0; k < 9; ++k) g.Set({(k * 7) % 23, (k * 5 + 3) % 17}, Cell::kOccupied);
  const ReferenceField f(g, 0.4, 3);
  ASSERT_EQ(f.pyramid_levels(), 3);
  for (int h = 0; h <= 3; ++h) {
    const int size = 1 << h;
    for (int y = -size - 1; y <= 18; ++y) {
      for (int x = -size - 1; x <= 24; ++x) {
        double expected = f.AtCell(-100, -100);  // the cap
        for (int j = y; j < y + size; ++j) {
          for (int i = x; i < x + size; ++i) expected = std::min(expected, f.AtCell(i, j));
        }
        ASSERT_EQ(f.MinOverBlock(h, x, y), expected) << "level " << h << " at " << x << ", " << y;
      }
    }
  }
}

}  // namespace
}  // namespace dsloc
