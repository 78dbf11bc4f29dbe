// Occupancy grid cell lookup and cell centres, with and without origin yaw; bad geometry refused.
// Source: core/map/occupancy_grid.h.
#include "core/map/occupancy_grid.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

TEST(OccupancyGrid, CellLookupWithoutYaw) {
  const OccupancyGrid g(20, 10, 0.5, Pose2{-1.0, -2.0, 0.0});
  EXPECT_EQ(g.WorldToCell({-1.0, -2.0}), (CellIndex{0, 0}));
  EXPECT_EQ(g.WorldToCell({0.26, 0.1}), (CellIndex{2, 4}));
  EXPECT_FALSE(g.Contains(g.WorldToCell({-1.1, 0.0})));
  EXPECT_THAT(g.CellCenter({2, 4}), VecNear(Vec2{0.25, 0.25}, 1e-12));
  EXPECT_EQ(g.CountOf(Cell::kUnknown), 200u);
}

TEST(OccupancyGrid, OriginYawRotatesTheGrid) {
  const OccupancyGrid g(10, 10, 1.0, Pose2{0.0, 0.0, std::numbers::pi / 2});
  // Grid x runs along map +y.
  EXPECT_EQ(g.WorldToCell({-0.5, 3.5}), (CellIndex{3, 0}));
  EXPECT_THAT(g.CellCenter({3, 0}), VecNear(Vec2{-0.5, 3.5}, 1e-12));
}

TEST(OccupancyGrid, RejectsBadGeometry) {
  EXPECT_THROW(OccupancyGrid(0, 5, 0.1), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(5, 5, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
