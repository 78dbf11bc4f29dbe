// A uniform grid of buckets over a set of points, for the neighbours of a point within a reach.
// Source: Teschner et al. (2003), "Optimized Spatial Hashing for Collision Detection" (as a grid).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

class SpatialHash {
 public:
  // At most this many cells per axis; a wider spread of points gets larger cells.
  static constexpr int kMaxCellsPerAxis = 256;

  // Buckets `points` in square cells of at least `reach` (> 0) metres. Storage is reused
  // between builds: after the first builds of a run, none allocates.
  void Build(const std::vector<Vec2>& points, double reach);

  // The indices j > i of the points within `reach` of point i, ascending (the order of a
  // double loop over all pairs, so sums over them do not depend on the grid). `out` is
  // cleared first.
  void NeighboursAfter(std::size_t i, std::vector<std::size_t>& out) const;

 private:
  long CellX(double x) const;
  long CellY(double y) const;

  const std::vector<Vec2>* points_ = nullptr;
  double reach2_ = 0.0;
  double cell_ = 1.0;
  Vec2 origin_;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // [cell] first slot in items_; one more entry at the end
  std::vector<std::uint32_t> items_;  // point indices by cell, ascending within a cell
  std::vector<std::uint32_t> cell_of_;
};

}  // namespace dsloc
