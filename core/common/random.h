// Deterministic random streams: a fixed 64-bit engine (xoshiro256**) and our own distributions.
// Source: Blackman & Vigna, "Scrambled linear pseudorandom number generators" (2021); SplitMix64.
#pragma once

#include <cstdint>
#include <string_view>

namespace dsloc {

// One random stream. Streams are derived from (scenario seed, stream name) so that adding a new
// random consumer never shifts the numbers another component sees. No std::*_distribution is used:
// their output differs between standard libraries (README.md, Determinism).
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  // The stream named `name` under `seed` (FNV-1a of the name mixed with the seed).
  static Rng Stream(std::uint64_t seed, std::string_view name);

  std::uint64_t NextU64();
  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n); n > 0. Lemire's unbiased multiply-shift rejection.
  std::uint64_t UniformIndex(std::uint64_t n);
  // Standard normal through the Marsaglia polar method (only +,*,sqrt,log: reproducible).
  double Normal();
  double Normal(double mean, double sd) { return mean + sd * Normal(); }

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// FNV-1a 64-bit, used for stream names and trace hashes.
class Fnv1a {
 public:
  void Add(const void* data, std::size_t n);
  void AddU64(std::uint64_t v);
  void AddDouble(double v);  // the IEEE-754 bits, with -0.0 folded to 0.0 and NaNs made canonical
  void AddString(std::string_view s);
  std::uint64_t Digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace dsloc
