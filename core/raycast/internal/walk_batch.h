// Exact cell walks of a batch of rays to their first occupied cell: one at a time (the
// reference) or eight per AVX-512 register (private header). Source: Amanatides & Woo (1987).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/raycast/internal/grid_walk.h"

namespace dsloc::raycast_internal {

// A walk started in a cell of the grid, going on while its parameter is at most t_end.
struct WalkRay {
  GridWalkState walk;
  double t_end;
};

// The occupancy the walks read: row-major, 1 = occupied, readable 3 bytes past the last cell.
struct WalkGrid {
  const std::uint8_t* occupied;
  int width, height;
  double resolution;  // m per cell
};

// The range (m) of one walk: its parameter (times the resolution) where it is in an occupied
// cell, checked before each step; kNoReturn once past t_end or out of the grid.
double WalkOne(const WalkGrid& g, const WalkRay& ray);
// out[slots[k]] = WalkOne of rays[k], k < n; every kernel gives the same ranges bit for bit.
void WalkScalar(const WalkGrid& g, const WalkRay* rays, const std::size_t* slots, std::size_t n,
                double* out);
void WalkAvx512(const WalkGrid& g, const WalkRay* rays, const std::size_t* slots, std::size_t n,
                double* out);
// True when this CPU runs AVX-512 F and VL and the grid's cell indices fit 32 bits.
bool WalkAvx512Usable(const WalkGrid& g);
// WalkAvx512 where usable, else WalkScalar.
void Walk(const WalkGrid& g, const WalkRay* rays, const std::size_t* slots, std::size_t n,
          double* out);

}  // namespace dsloc::raycast_internal
