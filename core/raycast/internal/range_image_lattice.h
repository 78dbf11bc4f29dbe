// The range image's lattice codes and index arithmetic, shared by its build and its queries.
// Source: core/raycast/ray_cast_range_image.h (face codes, heading bins).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

namespace dsloc::raycast_internal {

inline constexpr std::uint16_t kMiss = 0xffff;  // the stored ray leaves the grid without a hit
inline constexpr std::uint16_t kSelf = 0xfffe;  // the lattice position lies in an occupied cell
inline constexpr std::uint16_t kYAxis = 0x8000;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Heading a (rad, any value) as a position in [0, bins) of the heading bins.
inline double BinPosition(double a, double bin_scale) {
  return (a - kTwoPi * std::floor(a * (1.0 / kTwoPi))) * bin_scale;
}

// Beam j's bin position in [0, bins) when beam 0's is `first` and they lie `step` bins apart:
// first + j step brought into range by whole turns (the vector kernel does the same operations).
inline double FanBinPosition(double first, std::size_t j, double step, double bins) {
  double q = first + static_cast<double>(j) * step;
  while (q >= bins) q -= bins;
  while (q < 0.0) q += bins;
  return q;
}

// floor() without the libm call (x must be within +-2^62).
inline long FloorToLong(double x) {
  const auto i = static_cast<long>(x);
  return i - (x < static_cast<double>(i) ? 1 : 0);
}

}  // namespace dsloc::raycast_internal
