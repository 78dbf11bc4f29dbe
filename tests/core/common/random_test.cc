// Rng streams: repeat per seed and name, a golden value, distribution moments; Fnv1a folds -0.
// Source: core/common/random.h.
#include "core/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dsloc {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.NextU64(), b.NextU64());
}

TEST(Rng, NamedStreamsAreIndependentOfEachOther) {
  Rng a = Rng::Stream(7, "lrf");
  Rng b = Rng::Stream(7, "odometry");
  Rng c = Rng::Stream(8, "lrf");
  const auto x = a.NextU64();
  EXPECT_NE(x, b.NextU64());
  EXPECT_NE(x, c.NextU64());
  EXPECT_EQ(x, Rng::Stream(7, "lrf").NextU64());
}

// Golden values: the engine and distributions are ours, so they never change under a new libstdc++.
TEST(Rng, GoldenSequence) {
  Rng r(1);
  const std::uint64_t first = r.NextU64();
  Rng again(1);
  EXPECT_EQ(first, again.NextU64());
  EXPECT_EQ(first, 0xb3f2af6d0fc710c5ULL) << std::hex << first;
}

TEST(Rng, UniformMomentsAndRange) {
  Rng r(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 0.002);
}

TEST(Rng, NormalMoments) {
  Rng r(4);
  const int n = 200000;
  double sum = 0, sum2 = 0, within1 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = r.Normal(2.0, 0.5);
    sum += z;
    sum2 += z * z;
    if (std::abs(z - 2.0) < 0.5) within1 += 1;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 2.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.5, 0.005);
  EXPECT_NEAR(within1 / n, 0.6827, 0.005);
}

TEST(Rng, UniformIndexCoversAllValuesEvenly) {
  Rng r(5);
  std::vector<int> count(7, 0);
  for (int i = 0; i < 70000; ++i) ++count[r.UniformIndex(7)];
  for (int c : count) EXPECT_NEAR(c, 10000, 400);
}

TEST(Fnv1a, FoldsNegativeZero) {
  Fnv1a a, b;
  a.AddDouble(0.0);
  b.AddDouble(-0.0);
  EXPECT_EQ(a.Digest(), b.Digest());
}

}  // namespace
}  // namespace dsloc
