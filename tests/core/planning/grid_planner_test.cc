// A* grid planning: a clear path through a wall's gap, none to blocked goals, an inflated start.
// Source: core/planning/grid_planner.h.
#include "core/planning/grid_planner.h"

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// 10 m x 6 m at 0.05 m with a border wall and an inner wall at x = 5 leaving a gap at the top.
OccupancyGrid WallWithGap() {
  OccupancyGrid g(200, 120, 0.05, {}, Cell::kFree);
  for (int x = 0; x < 200; ++x) {
    g.Set({x, 0}, Cell::kOccupied);
    g.Set({x, 119}, Cell::kOccupied);
  }
  for (int y = 0; y < 120; ++y) {
    g.Set({0, y}, Cell::kOccupied);
    g.Set({199, y}, Cell::kOccupied);
    if (y < 80) {
      for (int x = 98; x < 102; ++x) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

TEST(GridPlanner, GoesAroundTheWallThroughTheGap) {
  const GridPlanner planner(WallWithGap(), {0.3, 0.3, 3.0});
  const auto path = planner.Plan({2.0, 1.0}, {8.0, 1.0});
  ASSERT_GE(path.size(), 3u);
  EXPECT_THAT(path.front(), VecNear(Vec2{2.0, 1.0}, 1e-9));
  EXPECT_THAT(path.back(), VecNear(Vec2{8.0, 1.0}, 1e-9));
  double max_y = 0;
  for (const Vec2& p : path) {
    max_y = std::max(max_y, p.y);
    EXPECT_TRUE(planner.Traversable(p)) << p.x << " " << p.y;
  }
  EXPECT_GT(max_y, 4.0 + 0.3);  // through the gap above y = 4 m
  // Straight segments between waypoints keep clear of the walls.
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (int k = 0; k <= 20; ++k) {
      const Vec2 q = path[i] + (k / 20.0) * (path[i + 1] - path[i]);
      EXPECT_GT(planner.Clearance(q), 0.3) << q.x << " " << q.y;
    }
  }
}

TEST(GridPlanner, UnreachableAndBlockedGoalsGiveNoPath) {
  OccupancyGrid g = WallWithGap();
  for (int y = 80; y < 120; ++y) {
    for (int x = 98; x < 102; ++x) g.Set({x, y}, Cell::kOccupied);
  }
  const GridPlanner planner(g, {0.3, 0.3, 3.0});
  EXPECT_TRUE(planner.Plan({2.0, 1.0}, {8.0, 1.0}).empty());
  EXPECT_TRUE(planner.Plan({2.0, 1.0}, {5.0, 1.0}).empty());   // goal inside the wall
  EXPECT_TRUE(planner.Plan({2.0, 1.0}, {50.0, 1.0}).empty());  // outside the map
}

TEST(GridPlanner, UnknownCellsAreObstacles) {
  OccupancyGrid g(100, 100, 0.05, {}, Cell::kFree);
  for (int y = 0; y < 100; ++y) {
    for (int x = 40; x < 60; ++x) g.Set({x, y}, Cell::kUnknown);
  }
  EXPECT_TRUE(GridPlanner(g, {0.2, 0.2, 1.0}).Plan({0.5, 2.5}, {4.5, 2.5}).empty());
}

TEST(GridPlanner, StartInsideTheInflatedZoneCanLeave) {
  const GridPlanner planner(WallWithGap(), {0.3, 0.3, 3.0});
  EXPECT_FALSE(planner.Traversable({0.2, 3.0}));
  EXPECT_FALSE(planner.Plan({0.2, 3.0}, {3.0, 3.0}).empty());
}

}  // namespace
}  // namespace dsloc
