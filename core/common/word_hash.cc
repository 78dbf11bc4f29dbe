// WordHash: canonical doubles and strings folded a word at a time.
// Source: FNV-1a word-wise with a xorshift per step (see word_hash.h).
#include "core/common/word_hash.h"

#include <bit>
#include <cmath>
#include <limits>

namespace dsloc {

void WordHash::AddDouble(double v) {
  if (v == 0.0) v = 0.0;
  if (std::isnan(v)) v = std::numeric_limits<double>::quiet_NaN();
  AddU64(std::bit_cast<std::uint64_t>(v));
}

void WordHash::AddString(std::string_view s) {
  AddU64(s.size());
  std::uint64_t word = 0;
  int filled = 0;
  for (const char c : s) {
    word |= static_cast<std::uint64_t>(static_cast<unsigned char>(c)) << (8 * filled);
    if (++filled == 8) {
      AddU64(word);
      word = 0;
      filled = 0;
    }
  }
  if (filled > 0) AddU64(word);
}

}  // namespace dsloc
