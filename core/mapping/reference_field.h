// Metric distance to the nearest reference cell over a window grid, bilinear with its gradient.
// Source: exact EDT (core/map/distance_field.h) read like Hector SLAM's interpolated map access.
#pragma once

#include <vector>

#include "core/map/occupancy_grid.h"
#include "core/common/pose2.h"

namespace dsloc {

struct FieldSample {
  double distance = 0.0;  // m to the nearest occupied cell centre (capped)
  Vec2 gradient;          // d distance / d point, in the map frame
};

class ReferenceField {
 public:
  // Distances to the window's occupied cells, capped at max_distance (also outside the window).
  ReferenceField(const OccupancyGrid& window, double max_distance);

  // Bilinear interpolation between the four cell centres around p.
  FieldSample At(Vec2 p) const;
  // The cell holding p, and the distance of a cell (capped; outside the window too): the coarse
  // search moves by whole cells.
  CellIndex CellOf(Vec2 p) const;
  double AtCell(int x, int y) const;
  double max_distance() const { return max_distance_; }
  double resolution() const { return resolution_; }
  bool empty() const { return empty_; }

 private:
  int width_, height_;
  double resolution_;
  Vec2 origin_;
  double max_distance_;
  bool empty_;
  std::vector<float> metres_;
};

}  // namespace dsloc
