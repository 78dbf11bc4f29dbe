// Metric distance to the nearest reference cell over a window grid, bilinear with its gradient.
// Source: exact EDT (core/map/distance_field.h) read like Hector SLAM's interpolated map access.
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

struct FieldSample {
  double distance = 0.0;  // m to the nearest occupied cell centre (capped)
  Vec2 gradient;          // d distance / d point, in the map frame
};

class ReferenceField {
 public:
  // Distances to the window's occupied cells, capped at max_distance (also outside the window).
  // pyramid_levels > 0 also keeps, for h = 1..levels, the smallest distance over every
  // 2^h x 2^h block of cells: the bounds of a branch-and-bound search (Olson 2009).
  ReferenceField(const OccupancyGrid& window, double max_distance, int pyramid_levels = 0);
  // The field of another window (same cap and levels), reusing the buffers: the registration
  // rebuilds its window after every key scan.
  void Rebuild(const OccupancyGrid& window);

  // Bilinear interpolation between the four cell centres around p.
  FieldSample At(Vec2 p) const;
  // The cell holding p, and the distance of a cell (capped; outside the window too): the coarse
  // search moves by whole cells.
  CellIndex CellOf(Vec2 p) const;
  double AtCell(int x, int y) const {
    // Outside: the cap as stored inside (a float), so that a cell reads the same on either side.
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return static_cast<float>(max_distance_);
    return metres_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                   static_cast<std::size_t>(x)];
  }
  // The smallest AtCell over the cells [x, x + 2^h) x [y, y + 2^h); h = 0 is AtCell.
  double MinOverBlock(int h, int x, int y) const {
    if (h == 0) return AtCell(x, y);
    const int pad = (1 << h) - 1;
    const int i = x + pad, j = y + pad, w = width_ + pad;
    if (i < 0 || j < 0 || i >= w || j >= height_ + pad) return static_cast<float>(max_distance_);
    return pyramid_[static_cast<std::size_t>(h - 1)]
                   [static_cast<std::size_t>(j) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(i)];
  }
  int pyramid_levels() const { return levels_; }
  double max_distance() const { return max_distance_; }
  double resolution() const { return resolution_; }
  bool empty() const { return empty_; }

 private:
  int width_, height_;
  double resolution_;
  Vec2 origin_;
  double max_distance_;
  bool empty_;
  int levels_;
  std::vector<float> metres_;
  std::vector<float> rows_;  // scratch of the pyramid's row pass
  // pyramid_[h - 1]: (width + 2^h - 1) x (height + 2^h - 1) block minima, the block starting at
  // cell (x, y) stored at (x + 2^h - 1, y + 2^h - 1).
  std::vector<std::vector<float>> pyramid_;
};

}  // namespace dsloc
