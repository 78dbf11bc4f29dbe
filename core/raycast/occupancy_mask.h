// The occupancy mask the ray casters store and walk: one byte per cell, 1 = occupied.
// Source: dsloc; the casters' common semantics in core/raycast/ray_caster.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/map/occupancy_grid.h"

namespace dsloc {

// Row-major like the grid; free and unknown cells are transparent (0). Three zero bytes follow
// the last cell, so a 32-bit load at any cell stays inside the storage.
class OccupancyMask {
 public:
  explicit OccupancyMask(const OccupancyGrid& grid)
      : width_(grid.width()), height_(grid.height()), occupied_(grid.cells().size() + 3, 0) {
    for (std::size_t i = 0; i < grid.cells().size(); ++i) {
      occupied_[i] = grid.cells()[i] == Cell::kOccupied ? 1 : 0;
    }
  }

  int width() const { return width_; }
  int height() const { return height_; }
  bool Inside(long x, long y) const {
    return static_cast<unsigned long>(x) < static_cast<unsigned long>(width_) &&
           static_cast<unsigned long>(y) < static_cast<unsigned long>(height_);
  }
  // Cell (x, y), which must lie inside the grid.
  bool At(long x, long y) const {
    return occupied_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                     static_cast<std::size_t>(x)] != 0;
  }
  // False outside the grid (the space outside is empty).
  bool Occupied(long x, long y) const { return Inside(x, y) && At(x, y); }
  std::size_t MemoryBytes() const { return occupied_.size(); }
  const std::uint8_t* data() const { return occupied_.data(); }

 private:
  int width_, height_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace dsloc
