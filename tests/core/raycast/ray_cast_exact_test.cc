// The exact ray caster: hand-computed ranges, max range, walls, grid yaw, batch equal to Range().
// Source: core/raycast/ray_cast_exact.h.
#include "core/raycast/ray_cast_exact.h"

#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/random.h"
#include "tests/support/range_error.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// Room interior [0, 4] x [0, 3]; walls' inner faces at x = 0, x = 4, y = 0, y = 3.
TEST(ExactRayCaster, HandComputedRoomGeometry) {
  const ExactRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_NEAR(c.Range({1.0, 1.5}, 0.0, 25.0), 3.0, 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.5}, kPi, 25.0), 1.0, 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.5}, kPi / 2, 25.0), 1.5, 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.0}, kPi / 4, 25.0), 2.0 * std::sqrt(2.0), 1e-9);
  // atan2(1, 3): reaches x = 4 at y = 1.0 + 1.0 (3 m along x, 1 m along y).
  EXPECT_NEAR(c.Range({1.0, 1.0}, std::atan2(1.0, 3.0), 25.0), std::hypot(3.0, 1.0), 1e-9);
}

TEST(ExactRayCaster, SingleCellObstacle) {
  OccupancyGrid g(10, 10, 1.0, Pose2{}, Cell::kFree);
  g.Set({7, 2}, Cell::kOccupied);  // spans [7, 8] x [2, 3]
  const ExactRayCaster c(g);
  EXPECT_NEAR(c.Range({0.5, 2.5}, 0.0, 25.0), 6.5, 1e-12);
  EXPECT_NEAR(c.Range({7.5, 0.5}, kPi / 2, 25.0), 1.5, 1e-12);
  EXPECT_EQ(c.Range({0.5, 3.5}, 0.0, 25.0), kNoReturn);  // passes above it
}

TEST(ExactRayCaster, MaxRangeGivesNoReturn) {
  const ExactRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_EQ(c.Range({1.0, 1.5}, 0.0, 2.5), kNoReturn);
  EXPECT_NEAR(c.Range({1.0, 1.5}, 0.0, 3.0), 3.0, 1e-9);
  // A grid with no occupied cell never returns.
  const ExactRayCaster empty(OccupancyGrid(20, 20, 0.1, Pose2{}, Cell::kFree));
  EXPECT_EQ(empty.Range({1.0, 1.0}, 0.3, 25.0), kNoReturn);
}

TEST(ExactRayCaster, InsideWallAndOutsideMap) {
  const ExactRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_EQ(c.Range({-0.05, 1.5}, 0.0, 25.0), 0.0);  // inside the left wall
  // From outside the grid (x < -0.2), the ray enters the grid and hits the wall's outer face.
  EXPECT_NEAR(c.Range({-5.0, 1.5}, 0.0, 25.0), 4.9, 1e-9);
  EXPECT_EQ(c.Range({-5.0, 1.5}, kPi, 25.0), kNoReturn);  // looking away from the grid
}

TEST(ExactRayCaster, GridYawRotatesTheWorld) {
  OccupancyGrid g(10, 10, 1.0, Pose2{2.0, 1.0, kPi / 2}, Cell::kFree);
  g.Set({7, 2}, Cell::kOccupied);  // grid x runs along map +y
  const ExactRayCaster c(g);
  const Vec2 origin = g.LocalToWorld({0.5, 2.5});
  EXPECT_NEAR(c.Range(origin, kPi / 2, 25.0), 6.5, 1e-9);
}

// The batch (eight walks per AVX-512 register where the CPU has it) gives Range() of every beam
// bit for bit: the hall and a rotated grid, poses inside, in walls and outside, three fans.
TEST(ExactRayCaster, BatchEqualsRangeBitForBit) {
  OccupancyGrid rotated = SyntheticHall();
  rotated = OccupancyGrid(rotated.width(), rotated.height(), rotated.resolution(),
                          Pose2{-3.0, 1.5, 0.7}, Cell::kFree);
  for (int k = 0; k < rotated.width(); k += 7)
    rotated.Set({k, (k * 13) % rotated.height()}, Cell::kOccupied);
  const std::vector<BeamFan> fans = {
      PaperFan(), {-kPi, 2 * kPi / 360, 360, 30.0}, {1.0, -0.01, 37, 3.0}};
  for (const OccupancyGrid& g : {SyntheticHall(), rotated}) {
    const ExactRayCaster c(g);
    std::vector<Pose2> poses = RandomFreePoses(g, 30, 7);
    Rng rng(8);
    const Vec2 corner = g.CellCenter({0, 0});
    for (int k = 0; k < 30; ++k) {
      poses.push_back({corner.x + rng.Uniform(-5.0, 15.0), corner.y + rng.Uniform(-5.0, 40.0),
                       rng.Uniform(-7.0, 7.0)});
    }
    for (const BeamFan& fan : fans) {
      const std::vector<double> batch = c.ScanBatch(poses, fan);
      ASSERT_EQ(batch.size(), poses.size() * static_cast<std::size_t>(fan.count));
      for (std::size_t i = 0; i < poses.size(); ++i) {
        for (int j = 0; j < fan.count; ++j) {
          const double a = poses[i].theta + fan.angle_min + j * fan.angle_increment;
          const double one = c.Range(poses[i].Translation(), a, fan.max_range);
          const double b =
              batch[i * static_cast<std::size_t>(fan.count) + static_cast<std::size_t>(j)];
          ASSERT_EQ(std::memcmp(&one, &b, sizeof one), 0) << "pose " << i << " beam " << j;
        }
      }
    }
  }
}

}  // namespace
}  // namespace dsloc
