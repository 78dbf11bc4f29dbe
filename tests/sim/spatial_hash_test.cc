// SpatialHash gives the double loop's neighbour pairs in its order and refuses a reach <= 0.
// Source: sim/spatial_hash.h.
#include "sim/spatial_hash.h"

#include <gtest/gtest.h>

#include "core/common/random.h"

namespace dsloc {
namespace {

// The grid's pairs are those of the double loop over all points, in the same order, for points
// bunched in one cell, spread over a hall and spread far wider than the grid's cell cap.
TEST(SpatialHash, NeighboursAreThoseOfTheDoubleLoopInItsOrder) {
  Rng rng(3);
  for (const double spread : {0.5, 35.0, 5000.0}) {
    std::vector<Vec2> points;
    for (int i = 0; i < 300; ++i) {
      points.push_back({rng.Uniform(0.0, spread), rng.Uniform(0.0, spread / 3.0)});
    }
    for (int i = 0; i < 5; ++i) points.push_back({0.3 * spread + 0.4 * i, 0.1 * spread});
    points.push_back(points[10]);  // a duplicate
    SpatialHash hash;
    const double reach = 2.0;
    hash.Build(points, reach);
    std::vector<std::size_t> got;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<std::size_t> expected;
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        const Vec2 d = points[j] - points[i];
        if (Dot(d, d) <= reach * reach) expected.push_back(j);
      }
      hash.NeighboursAfter(i, got);
      EXPECT_EQ(got, expected) << "spread " << spread << " point " << i;
      pairs += got.size();
    }
    EXPECT_GT(pairs, 0u) << "spread " << spread;
  }
}

TEST(SpatialHash, RefusesAReachThatIsNotPositive) {
  SpatialHash hash;
  EXPECT_THROW(hash.Build({}, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(hash.Build({}, 1.0));
}

}  // namespace
}  // namespace dsloc
