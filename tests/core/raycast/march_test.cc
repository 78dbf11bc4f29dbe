// The ray-march kernels: scalar, AVX2 and AVX-512 lanes give MarchStep's ranges on each ray alone,
// bit for bit, including rays that start past their span or leave the grid.
// Source: core/raycast/internal/march.h.
#include "core/raycast/internal/march.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/common/random.h"
#include "core/map/distance_field.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc::raycast_internal {
namespace {

// Rays from uniform points of the grid in uniform directions, spans up to 600 cells; every 50th
// starts past its end, every 7th from outside the grid.
std::vector<MarchRay> RandomRays(const MarchField& f, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<MarchRay> rays;
  for (int i = 0; i < n; ++i) {
    const double a = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    const float ox = static_cast<float>(rng.Uniform(i % 7 == 0 ? -5.0 : 0.0, f.width));
    const float oy = static_cast<float>(rng.Uniform(0.0, f.height));
    const float t_end = static_cast<float>(rng.Uniform(0.0, 600.0));
    rays.push_back({ox, oy, static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)),
                    i % 50 == 0 ? t_end + 1.0f : 0.0f, t_end});
  }
  return rays;
}

std::vector<double> OneByOne(const MarchField& f, std::vector<MarchRay> rays) {
  std::vector<double> out;
  for (MarchRay& r : rays) {
    std::optional<double> range;
    while (!(range = MarchStep(f, r))) {
    }
    out.push_back(*range);
  }
  return out;
}

// Ranges written through a reversed slot table, so a kernel that mixed up slots would show.
std::vector<double> Batch(void (*kernel)(const MarchField&, const MarchRay*, const std::size_t*,
                                         std::size_t, double*),
                          const MarchField& f, const std::vector<MarchRay>& rays) {
  std::vector<std::size_t> slots(rays.size());
  for (std::size_t k = 0; k < rays.size(); ++k) slots[k] = rays.size() - 1 - k;
  std::vector<double> reversed(rays.size(), -1.0);
  kernel(f, rays.data(), slots.data(), rays.size(), reversed.data());
  return std::vector<double>(reversed.rbegin(), reversed.rend());
}

int BitMismatches(const std::vector<double>& a, const std::vector<double>& b) {
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) n += !(a[k] == b[k]);
  return n;
}

class MarchTest : public ::testing::Test {
 protected:
  MarchTest() : field_(SyntheticHall()) {}
  MarchField Field() const {
    return {field_.cells().data(), field_.width(), field_.height(), 0.05};
  }
  DistanceField field_;
};

TEST_F(MarchTest, ScalarLanesEqualOneRayAtATime) {
  const std::vector<MarchRay> rays = RandomRays(Field(), 5000, 3);
  const std::vector<double> want = OneByOne(Field(), rays);
  int hits = 0;
  for (double r : want) hits += std::isfinite(r);
  EXPECT_GT(hits, 2000);        // most rays hit a wall
  EXPECT_LT(hits, 5000 - 100);  // and some end without a return
  EXPECT_EQ(BitMismatches(Batch(MarchScalar, Field(), rays), want), 0);
  EXPECT_EQ(BitMismatches(Batch(March, Field(), rays), want), 0);
}

TEST_F(MarchTest, Avx2LanesEqualOneRayAtATime) {
  if (!MarchAvx2Usable(Field())) GTEST_SKIP() << "this CPU has no AVX2";
  for (const int n : {0, 1, 7, 17, 5000}) {
    const std::vector<MarchRay> rays = RandomRays(Field(), n, 4);
    EXPECT_EQ(BitMismatches(Batch(MarchAvx2, Field(), rays), OneByOne(Field(), rays)), 0)
        << n << " rays";
  }
}

TEST_F(MarchTest, Avx512LanesEqualOneRayAtATime) {
  if (!MarchAvx512Usable(Field())) GTEST_SKIP() << "this CPU has no AVX-512 F";
  for (const int n : {0, 1, 15, 33, 5000}) {
    const std::vector<MarchRay> rays = RandomRays(Field(), n, 5);
    EXPECT_EQ(BitMismatches(Batch(MarchAvx512, Field(), rays), OneByOne(Field(), rays)), 0)
        << n << " rays";
  }
}

// A grid without occupied cells has +inf everywhere: one step takes t to +inf, the next ends the
// ray without a return, in every kernel.
TEST(March, AFieldWithoutWallsEndsEveryRayWithoutAReturn) {
  const std::vector<float> cells(64 * 32, std::numeric_limits<float>::infinity());
  const MarchField f{cells.data(), 64, 32, 0.05};
  const std::vector<MarchRay> rays = RandomRays(f, 300, 9);
  const std::vector<double> want = OneByOne(f, rays);
  for (double r : want) EXPECT_EQ(r, kNoReturn);
  EXPECT_EQ(BitMismatches(Batch(MarchScalar, f, rays), want), 0);
  if (MarchAvx2Usable(f)) {
    EXPECT_EQ(BitMismatches(Batch(MarchAvx2, f, rays), want), 0);
  }
  if (MarchAvx512Usable(f)) {
    EXPECT_EQ(BitMismatches(Batch(MarchAvx512, f, rays), want), 0);
  }
}

}  // namespace
}  // namespace dsloc::raycast_internal
