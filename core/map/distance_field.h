// Euclidean distance from every cell centre to the nearest occupied cell centre, in cells.
// Source: Felzenszwalb & Huttenlocher exact EDT as provided by OpenCV distanceTransform (DIST_L2).
#pragma once

#include <vector>

#include "core/map/occupancy_grid.h"

namespace dsloc {

class DistanceField {
 public:
  // Occupied cells get 0; a grid without occupied cells gets +inf everywhere.
  explicit DistanceField(const OccupancyGrid& grid);
  int width() const { return width_; }
  int height() const { return height_; }
  // Distance in cells of cell (x, y); the caller checks the bounds.
  float AtCells(int x, int y) const {
    return cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(x)];
  }
  const std::vector<float>& cells() const { return cells_; }

 private:
  int width_, height_;
  std::vector<float> cells_;
};

}  // namespace dsloc
