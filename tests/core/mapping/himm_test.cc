// Tests of HIMM: beam updates, bounds, GRO growth, and the paper's recency argument.
// Source: Borenstein & Koren (1991); Lee & Chung (2006) Sec. II-C.
#include "core/mapping/himm.h"

#include <gtest/gtest.h>

namespace dsloc {
namespace {

// One beam along +x from the centre of cell (1, 5) ending in cell (8, 5) (0.1 m cells).
LaserScan Beam(double range) {
  LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = 0.01;
  s.range_min = 0.01;
  s.range_max = 10.0;
  s.ranges = {range};
  return s;
}
const Pose2 kSensor{0.15, 0.55, 0.0};

TEST(Himm, TraverseCellsVisitsEveryCellOnce) {
  const std::vector<CellIndex> c = TraverseCells({0.5, 0.5}, {3.5, 1.5});
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c.front(), (CellIndex{0, 0}));
  EXPECT_EQ(c.back(), (CellIndex{3, 1}));
  for (std::size_t i = 1; i < c.size(); ++i) {
    EXPECT_EQ(std::abs(c[i].x - c[i - 1].x) + std::abs(c[i].y - c[i - 1].y), 1);
  }
}

TEST(Himm, HitCellGainsThreeAndBeamCellsLoseOne) {
  HimmParams p = OriginalHimm();
  p.growth = false;
  Himm h(20, 10, 0.1, {}, p);
  h.Integrate(kSensor, Beam(0.7));  // ends at x = 0.85: cell 8
  EXPECT_EQ(h.Certainty({8, 5}), 3);
  EXPECT_EQ(h.Certainty({4, 5}), 0);  // clamped at 0
  EXPECT_TRUE(h.Touched({4, 5}));
  EXPECT_FALSE(h.Touched({9, 5}));
  const OccupancyGrid g = h.ToGrid();
  EXPECT_EQ(g.At({8, 5}), Cell::kFree);  // 3 < 7
  EXPECT_EQ(g.At({9, 5}), Cell::kUnknown);
  for (int i = 0; i < 2; ++i) h.Integrate(kSensor, Beam(0.7));
  EXPECT_EQ(h.ToGrid().At({8, 5}), Cell::kOccupied);  // 9 >= 7
}

TEST(Himm, OriginalSaturatesAtFifteenModifiedDoesNot) {
  Himm orig(20, 10, 0.1, {}, OriginalHimm());
  Himm mod(20, 10, 0.1, {}, ModifiedHimm());
  for (int i = 0; i < 10; ++i) {
    orig.Integrate(kSensor, Beam(0.7));
    mod.Integrate(kSensor, Beam(0.7));
  }
  EXPECT_EQ(orig.Certainty({8, 5}), 15);
  EXPECT_EQ(mod.Certainty({8, 5}), 30);
}

TEST(Himm, GrowthRaisesAHitBesideACertainCell) {
  Himm h(20, 10, 0.1, {}, OriginalHimm());
  for (int i = 0; i < 5; ++i) h.Integrate(kSensor, Beam(0.7));  // cell 8 -> 15
  LaserScan up = Beam(0.7);
  h.Integrate({0.15, 0.65, 0.0}, up);  // cell (8, 6), neighbour of the saturated (8, 5)
  EXPECT_GT(h.Certainty({8, 6}), 3);   // 3 + 0.5 * 15 -> 10
  EXPECT_EQ(h.ToGrid().At({8, 6}), Cell::kOccupied);
}

// The paper's argument: a cell empty most of the time but occupied during the last few scans
// (a person stopping) is occupied for the original HIMM and free for the modified one.
TEST(Himm, ModifiedForgetsRecentTransientsThatOriginalKeeps) {
  Himm orig(30, 10, 0.1, {}, OriginalHimm());
  Himm mod(30, 10, 0.1, {}, ModifiedHimm());
  for (Himm* h : {&orig, &mod}) {
    for (int i = 0; i < 40; ++i) h->Integrate(kSensor, Beam(2.0));  // wall at cell 21; 8 free
    for (int i = 0; i < 3; ++i) h->Integrate(kSensor, Beam(0.7));   // a person at cell 8
  }
  EXPECT_EQ(orig.ToGrid().At({8, 5}), Cell::kOccupied);
  EXPECT_EQ(mod.ToGrid().At({8, 5}), Cell::kFree);
  EXPECT_EQ(orig.ToGrid().At({21, 5}), Cell::kOccupied);
  EXPECT_EQ(mod.ToGrid().At({21, 5}), Cell::kOccupied);
}

TEST(Himm, BeamsOutsideTheGridAreIgnored) {
  Himm h(5, 5, 0.1, {}, OriginalHimm());
  h.Integrate({-3.0, -3.0, 0.5}, Beam(8.0));
  h.Integrate({0.25, 0.25, 0.0}, Beam(9.0));
  EXPECT_EQ(h.ToGrid().CountOf(Cell::kOccupied), 0u);
}

}  // namespace
}  // namespace dsloc
