// Tests of the initial sample sets: uniform over free space and Gaussian around a pose.
// Source: core/filter/sample_init.h; Lee & Chung (2006) Sec. III-C (1000 samples while global).
#include "core/filter/sample_init.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/filter/sample_variance.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

TEST(SampleInit, UniformSamplesLieInFreeSpace) {
  const OccupancyGrid g = SyntheticHall();
  Rng rng(1);
  const SampleSet s = InitUniformFree(g, 1000, rng);
  ASSERT_EQ(s.size(), 1000u);
  for (const Sample& x : s)
    EXPECT_EQ(g.AtOrUnknown(g.WorldToCell(x.pose.Translation())), Cell::kFree);
  EXPECT_GT(SampleVariance(s), 30.0);  // spread over the 10 m x 35 m hall: global
  EXPECT_THROW(InitUniformFree(OccupancyGrid(3, 3, 1.0), 10, rng), std::invalid_argument);
}

TEST(SampleInit, GaussianMoments) {
  Rng rng(2);
  const SampleSet s = InitGaussian({1.0, -2.0, 0.5}, 0.3, 0.1, 20000, rng);
  double mx = 0, vx = 0;
  for (const Sample& x : s) mx += x.pose.x / 20000;
  for (const Sample& x : s) vx += (x.pose.x - mx) * (x.pose.x - mx) / 20000;
  EXPECT_NEAR(mx, 1.0, 0.01);
  EXPECT_NEAR(vx, 0.09, 0.004);
  EXPECT_NEAR(SampleVariance(s), 2 * 0.09, 0.008);
}

}  // namespace
}  // namespace dsloc
