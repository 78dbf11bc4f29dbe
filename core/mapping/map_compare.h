// Occupied-cell agreement of two grids (precision, recall, F1 within a tolerance) and a difference
// image. Source: core/MAPPING.md (map comparison); grids may differ in size and origin.
#pragma once

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.h"

namespace dsloc {

struct MapAgreement {
  std::size_t built_occupied = 0;
  std::size_t reference_occupied = 0;
  std::size_t built_matched = 0;      // built occupied cells with a reference one within tolerance
  std::size_t reference_matched = 0;  // reference occupied cells with a built one within tolerance
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
};

// Cells are matched through their centres in the map frame; `tolerance_cells` is the Chebyshev
// radius in reference cells (1: the 3x3 neighbourhood).
MapAgreement CompareOccupied(const OccupancyGrid& built, const OccupancyGrid& reference,
                             int tolerance_cells = 1);

// BGR image on the reference grid (row 0 = top): black both occupied (within tolerance), red
// built only, blue reference only, light grey free in either, mid grey unknown in both.
cv::Mat DifferenceImage(const OccupancyGrid& built, const OccupancyGrid& reference,
                        int tolerance_cells = 1);

}  // namespace dsloc
