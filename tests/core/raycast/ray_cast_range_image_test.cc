// Tests of the range-image ray caster: hand geometry, edge cases, batch = single, error bound.
// Source: core/raycast/ray_cast_range_image.h; the bar is p99 <= 0.10 m against the exact method.
#include "core/raycast/ray_cast_range_image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "core/common/laser_scan.h"
#include "core/common/random.h"
#include "core/raycast/internal/range_image_common.h"
#include "core/raycast/ray_cast_exact.h"
#include "tests/support/range_error.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RangeImageRayCaster, HandComputedRoomGeometry) {
  const RangeImageRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_NEAR(c.Range({1.0, 1.5}, 0.0, 25.0), 3.0, 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.5}, kPi, 25.0), 1.0, 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.5}, -kPi / 2, 25.0), 1.5, 1e-9);
  // Off-lattice origin and off-bin heading: still exact on a straight wall.
  EXPECT_NEAR(c.Range({1.03, 1.47}, 0.1234, 25.0), 2.97 / std::cos(0.1234), 1e-9);
  EXPECT_NEAR(c.Range({1.0, 1.0}, kPi / 4, 25.0), 2.0 * std::sqrt(2.0), 1e-9);
}

TEST(RangeImageRayCaster, MaxRangeInsideWallAndOutsideMap) {
  const RangeImageRayCaster c(EmptyRoom(4.0, 3.0, 0.1));
  EXPECT_EQ(c.Range({1.0, 1.5}, 0.0, 2.5), kNoReturn);
  EXPECT_EQ(c.Range({-0.05, 1.5}, 0.0, 25.0), 0.0);
  EXPECT_EQ(c.Range({-0.05, 1.5}, kPi, 25.0), 0.0);
  EXPECT_NEAR(c.Range({-5.0, 1.5}, 0.0, 25.0), 4.9, 1e-9);
  EXPECT_EQ(c.Range({-5.0, 1.5}, kPi, 25.0), kNoReturn);
  EXPECT_EQ(c.Range({-5.0, 50.0}, 0.0, 25.0), kNoReturn);
  const RangeImageRayCaster empty(OccupancyGrid(20, 20, 0.1, Pose2{}, Cell::kFree));
  EXPECT_EQ(empty.Range({1.0, 1.0}, 0.3, 25.0), kNoReturn);
}

TEST(RangeImageRayCaster, AnglesWrapAndGridYawIsHonoured) {
  OccupancyGrid g(10, 10, 1.0, Pose2{2.0, 1.0, kPi / 2}, Cell::kFree);
  g.Set({7, 2}, Cell::kOccupied);
  const RangeImageRayCaster c(g);
  const Vec2 origin = g.LocalToWorld({0.5, 2.5});
  EXPECT_NEAR(c.Range(origin, kPi / 2, 25.0), 6.5, 1e-9);
  EXPECT_NEAR(c.Range(origin, kPi / 2 + 4 * kPi, 25.0), 6.5, 1e-9);
  EXPECT_NEAR(c.Range(origin, kPi / 2 - 6 * kPi, 25.0), 6.5, 1e-9);
}

TEST(RangeImageRayCaster, BatchEqualsSingleRays) {
  const OccupancyGrid g = SyntheticHall();
  const RangeImageRayCaster c(g, {2, 360});
  std::vector<Pose2> poses = RandomFreePoses(g, 40, 5);
  poses.push_back({-3.0, 4.0, 0.2});  // outside the grid: exact fallback
  const BeamFan fan = PaperFan();
  const std::vector<double> batch = c.ScanBatch(poses, fan);
  ASSERT_EQ(batch.size(), poses.size() * 181);
  // Against Range() of each beam's summed angle (Scan() is ScanBatch() of one pose, so comparing
  // with it would compare the batch with itself).
  int differ = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (std::size_t j = 0; j < 181; ++j) {
      const double a =
          poses[i].theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
      const double one = c.Range(poses[i].Translation(), a, fan.max_range);
      const double b = batch[i * 181 + j];
      const bool same = one == kNoReturn ? b == kNoReturn : std::abs(b - one) < 1e-9;
      differ += same ? 0 : 1;
    }
  }
  std::printf("range_image batch vs Range(): %d of %zu beams differ\n", differ, poses.size() * 181);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(c.Scan(poses[0], fan), std::vector<double>(batch.begin(), batch.begin() + 181));
}

// A room with random boxes and single occupied cells, some unknown cells, and the grid's frame
// rotated and shifted, so faces of every axis, direction and position occur.
OccupancyGrid ClutteredRoom(std::uint64_t seed) {
  Rng rng(seed);
  OccupancyGrid g(160, 120, 0.05, Pose2{-1.0, 2.0, 0.3}, Cell::kFree);
  for (int x = 0; x < 160; ++x) g.Set({x, 0}, Cell::kOccupied), g.Set({x, 119}, Cell::kOccupied);
  for (int y = 0; y < 120; ++y) g.Set({0, y}, Cell::kOccupied), g.Set({159, y}, Cell::kOccupied);
  for (int b = 0; b < 25; ++b) {
    const int x0 = static_cast<int>(rng.UniformIndex(150)),
              y0 = static_cast<int>(rng.UniformIndex(110));
    const int w = 1 + static_cast<int>(rng.UniformIndex(8)),
              h = 1 + static_cast<int>(rng.UniformIndex(8));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) g.Set({x, y}, Cell::kOccupied);
  }
  for (int k = 0; k < 200; ++k) {
    const int x = static_cast<int>(rng.UniformIndex(160)),
              y = static_cast<int>(rng.UniformIndex(120));
    g.Set({x, y}, k % 3 == 0 ? Cell::kUnknown : Cell::kOccupied);
  }
  return g;
}

// The vector kernel gives exactly the scalar query's ranges: on the hall
// and on cluttered rotated rooms, for the paper's fan, a full circle, a reversed fan and a fan
// with a beam count that leaves a partial register, from poses anywhere (also in walls and
// outside the grid).
TEST(RangeImageRayCaster, VectorKernelGivesTheScalarRangesBitForBit) {
  if (!raycast_internal::CommonFacesAvx512Usable()) {
    GTEST_SKIP() << "this CPU has no AVX-512 F/VL: the batch is scalar throughout";
  }
  const std::vector<BeamFan> fans = {PaperFan(),
                                     {-kPi, 2 * kPi / 360, 360, 30.0},
                                     {kPi / 2, -kPi / 180, 181, 8.0},
                                     {-1.0, 0.01, 203, 4.0}};
  std::vector<OccupancyGrid> maps = {SyntheticHall()};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) maps.push_back(ClutteredRoom(seed));
  std::size_t beams = 0;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    RangeImageParams params;
    const RangeImageRayCaster vector(maps[m], params);
    params.vector_kernel = false;
    const RangeImageRayCaster scalar(maps[m], params);
    std::vector<Pose2> poses = RandomFreePoses(maps[m], 60, 20 + m);
    Rng rng(40 + m);
    for (int k = 0; k < 40; ++k) {  // anywhere in and around the grid, walls included
      const Vec2 c = maps[m].CellCenter({0, 0});
      poses.push_back(
          {c.x + rng.Uniform(-2.0, 10.0), c.y + rng.Uniform(-2.0, 10.0), rng.Uniform(-4.0, 4.0)});
    }
    for (const BeamFan& fan : fans) {
      const std::vector<double> a = vector.ScanBatch(poses, fan), b = scalar.ScanBatch(poses, fan);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0)
            << "map " << m << " beam " << i << ": " << a[i] << " vs " << b[i];
      }
      beams += a.size();
    }
  }
  std::printf("range_image vector kernel: %zu beams equal to the scalar query\n", beams);
}

// The bar for a fast method: p99 absolute error <= 0.10 m against the exact method
// on random free poses of the hall with the paper's 181-beam, 25 m fan.
TEST(RangeImageRayCaster, ErrorAgainstExactOnRandomHallPoses) {
  const OccupancyGrid g = SyntheticHall();
  const RangeErrorStats s = CompareCasters(RangeImageRayCaster(g), ExactRayCaster(g),
                                           RandomFreePoses(g, 300, 11), PaperFan());
  RecordProperty("p99_m", std::to_string(s.p99));
  std::printf("range_image error vs exact: mean %.4f p50 %.4f p99 %.4f max %.3f m\n", s.mean, s.p50,
              s.p99, s.max);
  EXPECT_LE(s.p50, 1e-6) << "mean " << s.mean;
  EXPECT_LE(s.p99, 0.10) << "mean " << s.mean << " max " << s.max;
}

// Every error is a missed edge, so the result is never shorter than the exact range, and the
// four-position bracket misses fewer edges than the single position (0.24 % vs 0.5 % measured).
TEST(RangeImageRayCaster, ErrorsAreOnlyMissedEdgesAndBracketingHalvesThem) {
  const OccupancyGrid g = SyntheticHall();
  const ExactRayCaster exact(g);
  const std::vector<Pose2> poses = RandomFreePoses(g, 300, 12);
  const std::vector<double> ref = exact.ScanBatch(poses, PaperFan());
  double frac[2] = {0.0, 0.0};
  for (const bool bracket : {false, true}) {
    const RangeImageRayCaster c(g, {2, 360, bracket});
    const std::vector<double> r = c.ScanBatch(poses, PaperFan());
    int off = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double a = std::min(r[i], 25.0), b = std::min(ref[i], 25.0);
      ASSERT_GE(a, b - 1e-9) << "beam " << i;
      off += a - b > 0.10 ? 1 : 0;
    }
    frac[bracket ? 1 : 0] = static_cast<double>(off) / static_cast<double>(r.size());
  }
  std::printf("range_image beams off by > 0.10 m: one position %.3f %%, four positions %.3f %%\n",
              100 * frac[0], 100 * frac[1]);
  EXPECT_LT(frac[0], 0.01);
  EXPECT_LT(frac[1], frac[0] / 2);
}

}  // namespace
}  // namespace dsloc
