// The exact-walk kernels: scalar and AVX-512 lanes give WalkOne's ranges bit for bit, for
// batches that fill no register, part of one and many, through a reversed slot table.
// Source: core/raycast/internal/walk_batch.h.
#include "core/raycast/internal/walk_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/random.h"
#include "core/raycast/occupancy_mask.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc::raycast_internal {
namespace {

// Walks from uniform cells in uniform directions with spans up to 600 cells; every 40th has an
// empty span, every 9th is axis-parallel.
std::vector<WalkRay> RandomWalks(const WalkGrid& g, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<WalkRay> rays;
  for (int i = 0; i < n; ++i) {
    const double a = i % 9 == 0 ? (i % 4) * std::numbers::pi / 2
                                : rng.Uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 p{rng.Uniform(0.0, g.width), rng.Uniform(0.0, g.height)};
    const Vec2 d{std::cos(a), std::sin(a)};
    const GridWalk walk(p, d, 0.0, static_cast<long>(p.x), static_cast<long>(p.y));
    const double t_end = i % 40 == 0 ? -1.0 : rng.Uniform(0.0, 600.0);
    rays.push_back({walk.State(), t_end});
  }
  return rays;
}

TEST(WalkBatch, KernelsEqualOneWalkAtATime) {
  const OccupancyMask mask(SyntheticHall());
  const WalkGrid g{mask.data(), mask.width(), mask.height(), 0.05};
  for (const int n : {0, 1, 7, 17, 5000}) {
    const std::vector<WalkRay> rays = RandomWalks(g, n, 3 + static_cast<std::uint64_t>(n));
    std::vector<double> want;
    int hits = 0;
    for (const WalkRay& r : rays) {
      want.push_back(WalkOne(g, r));
      hits += std::isfinite(want.back()) ? 1 : 0;
    }
    if (n == 5000) {
      EXPECT_GT(hits, 2000);  // most walks reach a wall
      EXPECT_LT(hits, 4900);  // some end first
    }
    std::vector<std::size_t> slots(rays.size());
    for (std::size_t k = 0; k < rays.size(); ++k) slots[k] = rays.size() - 1 - k;
    for (const auto kernel : {WalkScalar, WalkAvx512, Walk}) {
      if (kernel == WalkAvx512 && !WalkAvx512Usable(g)) continue;
      std::vector<double> out(rays.size(), -1.0);
      kernel(g, rays.data(), slots.data(), rays.size(), out.data());
      for (std::size_t k = 0; k < rays.size(); ++k) {
        ASSERT_EQ(out[slots[k]], want[k]) << n << " walks, walk " << k;
      }
    }
  }
}

}  // namespace
}  // namespace dsloc::raycast_internal
