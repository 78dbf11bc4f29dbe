// Euclidean distance from every cell centre to the nearest occupied cell centre, in cells.
// Source: OpenCV cv::distanceTransform with DIST_L2 and DIST_MASK_PRECISE (exact EDT).
#include "core/map/distance_field.h"

#include <limits>
#include <opencv2/imgproc.hpp>

namespace dsloc {

DistanceField::DistanceField(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()), cells_(grid.cells().size()) {
  if (grid.CountOf(Cell::kOccupied) == 0) {
    std::fill(cells_.begin(), cells_.end(), std::numeric_limits<float>::infinity());
    return;
  }
  cv::Mat src(height_, width_, CV_8UC1);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      src.at<std::uint8_t>(y, x) = grid.At({x, y}) == Cell::kOccupied ? 0 : 255;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
             static_cast<std::size_t>(x)] = dist.at<float>(y, x);
    }
  }
}

}  // namespace dsloc
