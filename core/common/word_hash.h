// A fast 64-bit fingerprint over whole words, for hashing a run's state every tick.
// Source: FNV-1a (Fowler, Noll, Vo) taken a 64-bit word at a time, each step followed by a
// xorshift.
#pragma once

#include <cstdint>
#include <string_view>

namespace dsloc {

// Each step h <- xorshift((h ^ w) * p) is a bijection of h, so changing any one word of the
// stream always changes the digest; the xorshift carries high bits down, which plain word-wise
// FNV-1a never does.
class WordHash {
 public:
  void AddU64(std::uint64_t v) {
    h_ ^= v;
    h_ *= 0x100000001b3ULL;
    h_ ^= h_ >> 29;
  }
  void AddI64(std::int64_t v) { AddU64(static_cast<std::uint64_t>(v)); }
  void AddBool(bool v) { AddU64(v ? 1 : 0); }
  void AddDouble(double v);  // the IEEE-754 bits, with -0.0 folded to 0.0 and NaNs made canonical
  void AddString(std::string_view s);  // the length, then the bytes eight at a time
  std::uint64_t Digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace dsloc
