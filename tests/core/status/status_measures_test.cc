// Tests of the status measures: v(s), reliability, corruption, the polygonal test, longer beams.
// Source: core/status/status_measures.h; scans built inline.
#include "core/status/status_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/filter/sample_variance.h"

namespace dsloc {
namespace {

LaserScan ScanOf(std::vector<double> r) {
  LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = 0.01;
  s.range_min = 0.1;
  s.range_max = 25.0;
  s.ranges = std::move(r);
  return s;
}

TEST(SampleVariance, Equation7InSquareMetres) {
  // Four samples at (+-1, +-2): mean 0, every squared distance 5 -> v(s) = 5 m^2.
  const SampleSet s = {{{1, 2, 0}, 1}, {{-1, 2, 0}, 1}, {{1, -2, 0}, 1}, {{-1, -2, 0}, 1}};
  EXPECT_DOUBLE_EQ(SampleVariance(s), 5.0);
  EXPECT_DOUBLE_EQ(SampleVariance({}), 0.0);
}

TEST(CorruptionPercent, FortyPercentBlockedBeams) {
  const std::vector<double> ref(100, 5.0);
  std::vector<double> r(100, 5.1);          // 2 % error: fine
  for (int j = 0; j < 40; ++j) r[j] = 1.0;  // a person in front of 40 beams
  const LaserScan s = ScanOf(r);
  EXPECT_DOUBLE_EQ(CorruptionPercent(s, ref, 0.10), 40.0);
  EXPECT_DOUBLE_EQ(ReliabilityPercent(s, ref, 0.10), 60.0);
}

TEST(CorruptionPercent, NoReturnAndInvalidBeams) {
  const std::vector<double> ref = {5.0, kNoReturn, kNoReturn, 5.0, 5.0};
  // beam 0: no return where a wall is (corrupted); 1: no return, no wall (fine);
  // 2: a return where nothing is expected (corrupted); 3: NaN (not counted); 4: exact.
  const LaserScan s = ScanOf({kNoReturn, kNoReturn, 3.0, std::nan(""), 5.0});
  EXPECT_DOUBLE_EQ(CorruptionPercent(s, ref, 0.10), 50.0);
  EXPECT_DOUBLE_EQ(ReliabilityPercent(s, ref, 0.10), 50.0);
  EXPECT_DOUBLE_EQ(CorruptionPercent(ScanOf({}), {}, 0.10), 0.0);
}

TEST(LongerPercent, OnlyBeamsReadingLongerThanTheReferenceCount) {
  const std::vector<double> ref = {5.0, 5.0, 5.0, 5.0, 2.0, 5.0};
  // beam 0: a person in front (shorter, not counted); 1: 8 % longer (within 10 %); 2: 20 % longer;
  // 3: no return where a wall is (counts as range_max: longer); 4: NaN (not usable);
  // 5: below range_min (not usable).
  const LaserScan s = ScanOf({1.0, 5.4, 6.0, kNoReturn, std::nan(""), 0.05});
  EXPECT_DOUBLE_EQ(LongerPercent(s, ref, 0.10), 50.0);
  EXPECT_DOUBLE_EQ(LongerPercent(ScanOf({}), {}, 0.10), 0.0);
}

TEST(InformativeBeams, BlanksOnlyPairsWithNeitherReadingNorReference) {
  const std::vector<double> ref = {kNoReturn, kNoReturn, 5.0, 30.0};
  const LaserScan s = ScanOf({kNoReturn, 4.0, kNoReturn, 26.0});
  const LaserScan out = InformativeBeams(s, ref);
  ASSERT_EQ(out.ranges.size(), 4u);
  EXPECT_TRUE(std::isnan(out.ranges[0]));  // no return, nothing expected: says nothing
  EXPECT_EQ(out.ranges[1], 4.0);
  EXPECT_EQ(out.ranges[2], kNoReturn);     // a wall was expected: informative
  EXPECT_TRUE(std::isnan(out.ranges[3]));  // both beyond range_max (25 m)
}

TEST(PolygonalTest, Equations5And6) {
  const HoughParams p;  // 45 deg vote angle, 2 m wall
  // 1 deg resolution: votes must exceed 45; 46 votes at rho 3 m is 2 pi 3 46 / 360 = 2.41 m.
  EXPECT_TRUE(IsPolygonal(true, {{3.0, 0.0, 46}}, 1.0, p));
  EXPECT_FALSE(IsPolygonal(true, {{3.0, 0.0, 45}}, 1.0, p));   // eq. (5) fails
  EXPECT_FALSE(IsPolygonal(true, {{2.0, 0.0, 50}}, 1.0, p));   // 1.75 m: eq. (6) fails
  EXPECT_FALSE(IsPolygonal(false, {{3.0, 0.0, 46}}, 1.0, p));  // no feature map
  EXPECT_TRUE(IsPolygonal(true, {{3.0, 0.0, 91}}, 0.5, p));    // 0.5 deg: threshold 90 votes
}

TEST(EvaluateStatus, PaperThresholds) {
  const StatusThresholds t;
  const StatusReport a = EvaluateStatus(91.5, 12.0, 13.4, false, t);  // Fig. 6(a)
  EXPECT_TRUE(a.global);
  EXPECT_FALSE(a.reliable);
  EXPECT_FALSE(a.dynamic);
  const StatusReport c = EvaluateStatus(29.99, 74.0, 55.0, false, t);  // 6(c) with 8(c)'s crowd
  EXPECT_FALSE(c.global);
  EXPECT_TRUE(c.reliable);
  EXPECT_TRUE(c.dynamic);
  EXPECT_FALSE(EvaluateStatus(1.0, 99.0, 49.8, false, t).dynamic);
}

// The localizer evaluates before the update with only the corruption ratio (NaN while the
// position is unknown) and after it with every measure: an unknown measure compares false.
TEST(EvaluateStatus, UnknownMeasuresCompareFalse) {
  const StatusThresholds t;
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  const StatusReport before = EvaluateStatus(unknown, unknown, unknown, true, t);
  EXPECT_FALSE(before.global);
  EXPECT_FALSE(before.reliable);
  EXPECT_FALSE(before.dynamic);  // no dead-reckoning pose: static (t3)
  EXPECT_TRUE(before.polygonal);
  EXPECT_TRUE(std::isnan(before.corruption_percent));
  EXPECT_TRUE(EvaluateStatus(unknown, unknown, 50.1, false, t).dynamic);
  EXPECT_FALSE(EvaluateStatus(30.0, 50.0, 50.0, false, t).global);  // thresholds: > , >=, >
  EXPECT_TRUE(EvaluateStatus(30.0, 50.0, 50.0, false, t).reliable);
  EXPECT_FALSE(EvaluateStatus(30.0, 50.0, 50.0, false, t).dynamic);
}

}  // namespace
}  // namespace dsloc
