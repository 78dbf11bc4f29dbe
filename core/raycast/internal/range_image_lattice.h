// The range image's lattice codes and index arithmetic, shared by its build and its queries.
// Source: core/raycast/ray_cast_range_image.h (face codes, heading bins).
#pragma once

#include <cmath>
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

// floor() without the libm call (x must be within +-2^62).
inline long FloorToLong(double x) {
  const auto i = static_cast<long>(x);
  return i - (x < static_cast<double>(i) ? 1 : 0);
}

}  // namespace dsloc::raycast_internal
