// The range image's common case for a fan of beams from one origin, eight beams per AVX-512
// register (private header). Source: core/raycast/ray_cast_range_image.h (candidate faces).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/raycast/occupancy_mask.h"

namespace dsloc::raycast_internal {

// Per cell, whether it and its neighbours across its low faces are occupied: bit 0 the cell,
// bit 1 the cell at x - 1, bit 2 the cell at y - 1 (outside the grid: free). A face line
// crossing at cell (x, y) is a free-to-occupied entry going up if bit 0 is set and the lower
// neighbour's bit is not, going down if the reverse. Row-major, three zero bytes after the
// last cell (so a 32-bit load at any cell stays inside).
std::vector<std::uint8_t> FaceEntryBits(const OccupancyMask& mask);

// One lattice position's stored faces and the entry bits they are checked against. `faces`
// must be readable 2 bytes past its last entry (a 32-bit load at the last one).
struct FaceRowView {
  const std::uint16_t* faces;  // `bins` face codes of the position's stored headings
  int bins;
  const std::uint8_t* entry_bits;  // FaceEntryBits, width x height
  int width, height;               // < 32766 each
  double t_limit;                  // cells; a face line crossed farther lies outside the grid
};

// The beams: direction j is the sensor-frame unit (ux[j], uy[j]) rotated by (c, s); its
// heading's bin position is FanBinPosition(first_bin, j, bin_step, bins); the origin (ox, oy) is
// in cells, inside the grid.
struct FanView {
  double ox, oy, c, s;
  const double* ux;
  const double* uy;
  double first_bin, bin_step;
  std::size_t n;
  double resolution;  // m per cell
  double max_range;   // m; a longer range is kNoReturn
};

// A beam the kernel leaves to the scalar query. With `verdict`, best and rejected are the
// candidates' verdict as the scalar query finds it (the nearest face the real ray enters, the
// nearest it crosses ahead without entering; +inf: none), so only the cell walk is left;
// without, the scalar query starts over.
struct RestBeam {
  std::uint32_t beam;
  bool verdict;
  double best, rejected;
};

// For each beam whose bracketing stored faces settle its range without a cell walk (the
// nearest one the real ray enters from a free cell, with no rejected face before it), out[j] is
// the range exactly as the scalar query computes it, bit for bit. The other beams go to rest[]
// in order (their out[j] untouched); returns their count.
std::size_t CommonFacesAvx512(const FaceRowView& row, const FanView& fan, double* out,
                              RestBeam* rest);
// True when this CPU runs AVX-512 F and VL.
bool CommonFacesAvx512Usable();

}  // namespace dsloc::raycast_internal
