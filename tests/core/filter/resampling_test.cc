// Weight normalisation guards, low-variance resampling counts and the effective sample size.
// Source: core/filter/resampling.h.
#include "core/filter/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

namespace dsloc {
namespace {

TEST(Normalize, GuardsNonFiniteAndNegativeWeights) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const NormalizedWeights w = Normalize({1.0, nan, -2.0, inf, 3.0});
  EXPECT_FALSE(w.degenerate);
  EXPECT_DOUBLE_EQ(w.weights[0], 0.25);
  EXPECT_DOUBLE_EQ(w.weights[1], 0.0);
  EXPECT_DOUBLE_EQ(w.weights[2], 0.0);
  EXPECT_DOUBLE_EQ(w.weights[3], 0.0);
  EXPECT_DOUBLE_EQ(w.weights[4], 0.75);
}

TEST(Normalize, AllZeroBecomesUniformAndFlagged) {
  const NormalizedWeights w = Normalize({0.0, 0.0, 0.0, 0.0});
  EXPECT_TRUE(w.degenerate);
  for (double x : w.weights) EXPECT_DOUBLE_EQ(x, 0.25);
  EXPECT_TRUE(Normalize({}).weights.empty());
  const double big = std::numeric_limits<double>::max();
  EXPECT_TRUE(Normalize({big, big}).degenerate);  // sum overflows
}

TEST(LowVarianceResample, KeepsExpectedCounts) {
  // Expected copies n * w_i = 4, 2, 1, 1 are integers: low-variance resampling hits them exactly.
  const SampleSet s = {{{0, 0, 0}, 0.5}, {{1, 0, 0}, 0.25}, {{2, 0, 0}, 0.125}, {{3, 0, 0}, 0.125}};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    const SampleSet r = LowVarianceResample(s, 8, rng);
    std::map<double, int> count;
    for (const Sample& x : r) ++count[x.pose.x];
    EXPECT_EQ(count[0.0], 4);
    EXPECT_EQ(count[1.0], 2);
    EXPECT_EQ(count[2.0], 1);
    EXPECT_EQ(count[3.0], 1);
  }
}

TEST(LowVarianceResample, CountsAreFloorOrCeilOfExpectation) {
  Rng w(3);
  SampleSet s;
  for (int i = 0; i < 50; ++i) s.push_back({{static_cast<double>(i), 0, 0}, w.Uniform()});
  double sum = 0;
  for (const Sample& x : s) sum += x.weight;
  Rng rng(4);
  const SampleSet r = LowVarianceResample(s, 200, rng);
  ASSERT_EQ(r.size(), 200u);
  std::map<double, int> count;
  for (const Sample& x : r) ++count[x.pose.x];
  for (const Sample& x : s) {
    const double expected = 200 * x.weight / sum;
    EXPECT_GE(count[x.pose.x], std::floor(expected) - 1e-9);
    EXPECT_LE(count[x.pose.x], std::ceil(expected) + 1e-9);
  }
  EXPECT_DOUBLE_EQ(r[0].weight, 1.0 / 200);
}

TEST(LowVarianceResample, DegenerateWeightsStillResample) {
  const SampleSet s = {{{0, 0, 0}, std::nan("")}, {{1, 0, 0}, 0.0}};
  Rng rng(1);
  EXPECT_EQ(LowVarianceResample(s, 10, rng).size(), 10u);
  EXPECT_TRUE(LowVarianceResample({}, 10, rng).empty());
}

TEST(EffectiveSampleSize, UniformIsN) {
  EXPECT_DOUBLE_EQ(EffectiveSampleSize({0.25, 0.25, 0.25, 0.25}), 4.0);
  EXPECT_DOUBLE_EQ(EffectiveSampleSize({1.0, 0.0}), 1.0);
}

}  // namespace
}  // namespace dsloc
