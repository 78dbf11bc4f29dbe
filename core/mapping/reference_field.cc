// Metric distance field of a reference window with bilinear reads.
// Source: core/map/distance_field.h (OpenCV exact EDT); bilinear interpolation as in Hector SLAM.
#include "core/mapping/reference_field.h"

#include <algorithm>
#include <cmath>

#include "core/map/distance_field.h"

namespace dsloc {

ReferenceField::ReferenceField(const OccupancyGrid& window, double max_distance)
    : width_(window.width()),
      height_(window.height()),
      resolution_(window.resolution()),
      origin_(window.origin().Translation()),
      max_distance_(max_distance),
      empty_(window.CountOf(Cell::kOccupied) == 0) {
  const DistanceField field(window);
  metres_.resize(field.cells().size());
  for (std::size_t i = 0; i < metres_.size(); ++i) {
    metres_[i] = static_cast<float>(
        std::min(static_cast<double>(field.cells()[i]) * resolution_, max_distance_));
  }
}

double ReferenceField::AtCell(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return max_distance_;
  return metres_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                 static_cast<std::size_t>(x)];
}

CellIndex ReferenceField::CellOf(Vec2 p) const {
  return {static_cast<int>(std::floor((p.x - origin_.x) / resolution_)),
          static_cast<int>(std::floor((p.y - origin_.y) / resolution_))};
}

FieldSample ReferenceField::At(Vec2 p) const {
  // Continuous coordinates in cells, with cell centres at integers.
  const double u = (p.x - origin_.x) / resolution_ - 0.5;
  const double v = (p.y - origin_.y) / resolution_ - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const int x = static_cast<int>(fu), y = static_cast<int>(fv);
  const double a = u - fu, b = v - fv;
  const double d00 = AtCell(x, y), d10 = AtCell(x + 1, y);
  const double d01 = AtCell(x, y + 1), d11 = AtCell(x + 1, y + 1);
  FieldSample s;
  s.distance = (1 - b) * ((1 - a) * d00 + a * d10) + b * ((1 - a) * d01 + a * d11);
  s.gradient = {((1 - b) * (d10 - d00) + b * (d11 - d01)) / resolution_,
                ((1 - a) * (d01 - d00) + a * (d11 - d10)) / resolution_};
  return s;
}

}  // namespace dsloc
