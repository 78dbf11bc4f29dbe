// WordHash digests change with any bit, the word order or a string's bytes; -0 and NaNs fold.
// Source: core/common/word_hash.h.
#include "core/common/word_hash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace dsloc {
namespace {

std::uint64_t HashOf(const std::vector<std::uint64_t>& words) {
  WordHash h;
  for (const std::uint64_t w : words) h.AddU64(w);
  return h.Digest();
}

TEST(WordHash, ChangingAnyOneBitOfAnyWordChangesTheDigest) {
  const std::vector<std::uint64_t> base = {1, 2, 3, 0x8000000000000000ULL, 5};
  std::set<std::uint64_t> seen = {HashOf(base)};
  for (std::size_t i = 0; i < base.size(); ++i) {
    for (int bit = 0; bit < 64; ++bit) {
      std::vector<std::uint64_t> changed = base;
      changed[i] ^= std::uint64_t{1} << bit;
      seen.insert(HashOf(changed));
    }
  }
  EXPECT_EQ(seen.size(), 1 + base.size() * 64);  // no two of the 321 streams collide
}

TEST(WordHash, AHighBitReachesTheLowHalfOfTheDigest) {
  const std::uint64_t a = HashOf({0, 7});
  const std::uint64_t b = HashOf({0x8000000000000000ULL, 7});
  EXPECT_NE(a & 0xffffffffULL, b & 0xffffffffULL);
}

TEST(WordHash, OrderMatters) { EXPECT_NE(HashOf({1, 2}), HashOf({2, 1})); }

TEST(WordHash, FoldsNegativeZeroAndNaNs) {
  WordHash a, b, c, d;
  a.AddDouble(0.0);
  b.AddDouble(-0.0);
  EXPECT_EQ(a.Digest(), b.Digest());
  c.AddDouble(std::numeric_limits<double>::quiet_NaN());
  d.AddDouble(-std::numeric_limits<double>::signaling_NaN());
  EXPECT_EQ(c.Digest(), d.Digest());
  WordHash inf;
  inf.AddDouble(std::numeric_limits<double>::infinity());
  EXPECT_NE(inf.Digest(), c.Digest());
}

TEST(WordHash, StringsOfDifferentLengthOrBytesDiffer) {
  auto of = [](std::string_view s) {
    WordHash h;
    h.AddString(s);
    return h.Digest();
  };
  EXPECT_NE(of("a"), of(std::string_view("a\0", 2)));
  EXPECT_NE(of("P16"), of("P15"));
  EXPECT_NE(of("abcdefgh"), of("abcdefgi"));
  EXPECT_NE(of("abcdefghX"), of("abcdefghY"));
  EXPECT_EQ(of("P16"), of("P16"));
}

}  // namespace
}  // namespace dsloc
