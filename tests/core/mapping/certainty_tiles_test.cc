// Tests of the tiled certainty lattice: unobserved vs zero, negative coordinates, ordered reads.
// Source: core/mapping/certainty_tiles.h.
#include "core/mapping/certainty_tiles.h"

#include <gtest/gtest.h>

#include <vector>

namespace dsloc {
namespace {

TEST(CertaintyTiles, TellsUnobservedFromZeroAcrossTileAndSignBoundaries) {
  CertaintyTiles t;
  EXPECT_EQ(t.Get(0, 0), CertaintyTiles::kUnobserved);
  t.At(-1, -1) -= 1;
  t.At(63, 64) += 3;
  t.At(64, 63);
  EXPECT_EQ(t.Get(-1, -1), -1);
  EXPECT_EQ(t.Get(63, 64), 3);
  EXPECT_EQ(t.Get(64, 63), 0);
  EXPECT_EQ(t.Get(0, 0), CertaintyTiles::kUnobserved);  // same tile as (63, 63), untouched
  EXPECT_EQ(t.Get(-64, -1), CertaintyTiles::kUnobserved);
  EXPECT_EQ(t.tiles(), 3u);
}

TEST(CertaintyTiles, ForEachInVisitsObservedCellsOfTheRectangleOnly) {
  CertaintyTiles t;
  t.At(-70, 5) = 4;
  t.At(10, 5) = 7;
  t.At(10, 200) = 1;  // outside the rectangle
  std::vector<std::vector<int>> seen;
  t.ForEachIn(-100, 0, 50, 10, [&](int x, int y, int c) { seen.push_back({x, y, c}); });
  EXPECT_EQ(seen, (std::vector<std::vector<int>>{{-70, 5, 4}, {10, 5, 7}}));
  const CertaintyTiles copy = t;  // a copy reads the same (its cache starts empty)
  EXPECT_EQ(copy.Get(10, 5), 7);
}

}  // namespace
}  // namespace dsloc
