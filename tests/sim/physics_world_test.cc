// The physics world: rasterised walls and exhibits, doors, bitmap edges, the nearest wall point.
// Source: sim/physics_world.h.
#include "sim/physics_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

TEST(PhysicsWorld, RasterizesWallsAndExhibits) {
  WorldDescription w = testing_worlds::Room();
  w.circles.push_back({{3.0, 3.0}, 0.5, 2.0});
  w.boxes.push_back({{7.0, 7.0}, {1.0, 0.5}, 0.0, 1.0});
  PhysicsWorld world(w);
  const OccupancyGrid g = world.Rasterize(0.05, 0.2);
  auto at = [&](double x, double y) { return g.At(g.WorldToCell({x, y})); };
  EXPECT_EQ(at(5.0, 0.0), Cell::kOccupied);
  EXPECT_EQ(at(9.97, 5.0), Cell::kOccupied);
  EXPECT_EQ(at(5.0, 5.0), Cell::kFree);
  EXPECT_EQ(at(3.0, 3.0), Cell::kOccupied);
  EXPECT_EQ(at(3.0, 3.45), Cell::kOccupied);
  EXPECT_EQ(at(3.0, 3.6), Cell::kFree);
  EXPECT_EQ(at(7.45, 7.2), Cell::kOccupied);
  EXPECT_EQ(at(7.6, 7.0), Cell::kFree);
  EXPECT_EQ(at(-0.25, 5.0), Cell::kFree);  // outside the walls, inside the margin
  // Circle area: pi 0.5^2 / 0.05^2 = 314 cells, within the discretisation.
  int circle_cells = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.At({x, y}) == Cell::kOccupied && (g.CellCenter({x, y}) - Vec2{3, 3}).Norm() < 0.8) {
        ++circle_cells;
      }
    }
  }
  EXPECT_NEAR(circle_cells, 314, 40);
}

TEST(PhysicsWorld, OpenDoorsLetRaysThroughClosedDoorsDoNot) {
  WorldDescription w = testing_worlds::Room();
  w.walls.push_back({{5, 0}, {5, 10}, 0.2, 2.5, {{2.0, 1.0, true}, {8.0, 1.0, false}}});
  PhysicsWorld world(w);
  // Through the open door at y = 2: the far wall (x = 9.9) is 7.9 m from x = 2.
  EXPECT_NEAR(world.RayCast({2.0, 2.0}, 0.0, 30.0, 0.3, nullptr).range, 7.9, 1e-4);
  // The closed door at y = 8 is a thin panel in the wall's centre line.
  EXPECT_NEAR(world.RayCast({2.0, 8.0}, 0.0, 30.0, 0.3, nullptr).range, 2.975, 1e-3);
  // Solid wall elsewhere: face at x = 4.9.
  EXPECT_NEAR(world.RayCast({2.0, 5.0}, 0.0, 30.0, 0.3, nullptr).range, 2.9, 1e-4);
}

TEST(PhysicsWorld, BitmapBecomesEdgesAlongCellBorders) {
  // A 40 x 40 free map at 0.1 m with a 1 m x 1 m occupied block at cells 10..19.
  OccupancyGrid map(40, 40, 0.1, Pose2{-2.0, -2.0, 0.0}, Cell::kFree);
  for (int y = 10; y < 20; ++y) {
    for (int x = 10; x < 20; ++x) map.Set({x, y}, Cell::kOccupied);
  }
  WorldDescription w;
  w.name = "bitmap";
  PhysicsWorld world(w, map);
  // The block spans x, y in [-1, 0]: a ray from (-1.5, -0.5) along +x hits its face at x = -1.
  EXPECT_NEAR(world.RayCast({-1.5, -0.5}, 0.0, 10.0, 0.3, nullptr).range, 0.5, 1e-4);
  EXPECT_NEAR(world.RayCast({-0.5, 1.0}, -std::numbers::pi / 2, 10.0, 0.3, nullptr).range, 1.0,
              1e-4);
  // Nothing else in the map: a ray away from the block finds nothing.
  EXPECT_TRUE(std::isinf(world.RayCast({0.5, 0.5}, 0.0, 10.0, 0.3, nullptr).range));
  const OccupancyGrid back = world.Rasterize(0.1, 0.0);
  EXPECT_EQ(back.At(back.WorldToCell({-0.95, -0.5})), Cell::kOccupied);
}

TEST(PhysicsWorld, NearbyStaticFindsTheClosestWallPoint) {
  PhysicsWorld world(testing_worlds::Room());
  const auto near = world.NearbyStatic({0.5, 5.0}, 1.0);
  ASSERT_FALSE(near.empty());
  EXPECT_NEAR(near.front().distance, 0.4, 1e-5);
  EXPECT_NEAR(near.front().point.x, 0.1, 1e-5);
}

}  // namespace
}  // namespace dsloc
