// The map as a score grid for scan matching: exp(-d^2 / 2 sigma^2) of the distance d to the
// nearest occupied cell, and which cells a robot may stand in. Source: Thrun et al., Probabilistic
// Robotics, Sec. 6.4 (likelihood field); Olson (2009) correlative scan matching.
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

struct ScoreGridParams {
  double resolution = 0.1;  // m per cell; a whole multiple of the map's (coarser cells max-pool)
  double sigma = 0.15;      // m, Gaussian of the distance to the nearest obstacle
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateScoreGridParams(const ScoreGridParams& p);

class ScoreGrid {
 public:
  ScoreGrid(const OccupancyGrid& map, const ScoreGridParams& p);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Pose2& origin() const { return origin_; }  // of the map: grid-local <-> map frame
  // Score in [0, 1] of cell (x, y); 0 outside the grid.
  float At(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return scores_[Index(x, y)];
  }
  // Some map cell inside cell (x, y) is free (a robot centre may lie there).
  bool Free(int x, int y) const {
    return x >= 0 && y >= 0 && x < width_ && y < height_ && free_[Index(x, y)] != 0;
  }

 private:
  std::size_t Index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  int width_ = 0, height_ = 0;
  double resolution_ = 0.0;
  Pose2 origin_;
  std::vector<float> scores_;
  std::vector<std::uint8_t> free_;
};

}  // namespace dsloc
