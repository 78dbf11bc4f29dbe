// Precomputed window maxima of a score grid (one level per branch-and-bound height).
// Source: Hess et al. (2016), Sec. V-C; level h from level h-1 by the max of four shifted windows.
#include "core/matching/internal/max_pyramid.h"

#include <algorithm>

namespace dsloc::internal {

MaxPyramid::MaxPyramid(const ScoreGrid& grid, int depth) {
  levels_.reserve(static_cast<std::size_t>(depth) + 1);
  Level base{0, grid.width(), grid.height(), {}};
  base.cells.resize(static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height));
  for (int y = 0; y < base.height; ++y) {
    for (int x = 0; x < base.width; ++x) {
      base.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(base.width) +
                 static_cast<std::size_t>(x)] = grid.At(x, y);
    }
  }
  levels_.push_back(std::move(base));
  for (int h = 1; h <= depth; ++h) {
    const int half = 1 << (h - 1);
    Level l{(1 << h) - 1, grid.width() + (1 << h) - 1, grid.height() + (1 << h) - 1, {}};
    l.cells.resize(static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height));
    for (int py = 0; py < l.height; ++py) {
      for (int px = 0; px < l.width; ++px) {
        const int x = px - l.pad, y = py - l.pad;  // window [x, x + 2^h) = two of 2^(h-1) each
        const float m = std::max(std::max(Max(h - 1, x, y), Max(h - 1, x + half, y)),
                                 std::max(Max(h - 1, x, y + half), Max(h - 1, x + half, y + half)));
        l.cells[static_cast<std::size_t>(py) * static_cast<std::size_t>(l.width) +
                static_cast<std::size_t>(px)] = m;
      }
    }
    levels_.push_back(std::move(l));
  }
}

}  // namespace dsloc::internal
