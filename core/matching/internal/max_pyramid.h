// Precomputed window maxima of a score grid, one level per branch-and-bound height: level h holds
// at c the largest score in [c, c + 2^h) x [c, c + 2^h). Source: Hess et al. (2016), Real-time
// loop closure in 2D LIDAR SLAM, Sec. V-C (precomputed grids).
#pragma once

#include <vector>

#include "core/matching/score_grid.h"

namespace dsloc::internal {

class MaxPyramid {
 public:
  MaxPyramid(const ScoreGrid& grid, int depth);

  int depth() const { return static_cast<int>(levels_.size()) - 1; }
  // The largest score over the window of level h at cell c (0 where the window misses the grid).
  float Max(int h, int x, int y) const {
    const Level& l = levels_[static_cast<std::size_t>(h)];
    const int px = x + l.pad, py = y + l.pad;
    if (px < 0 || py < 0 || px >= l.width || py >= l.height) return 0.0f;
    return l.cells[static_cast<std::size_t>(py) * static_cast<std::size_t>(l.width) +
                   static_cast<std::size_t>(px)];
  }

 private:
  struct Level {
    int pad = 0;  // 2^h - 1: windows that start left of or below the grid still reach into it
    int width = 0, height = 0;
    std::vector<float> cells;
  };
  std::vector<Level> levels_;
};

}  // namespace dsloc::internal
