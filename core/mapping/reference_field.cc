// Metric distance field of a reference window with bilinear reads.
// Source: core/map/distance_field.h (OpenCV exact EDT); bilinear interpolation as in Hector SLAM.
#include "core/mapping/reference_field.h"

#include <algorithm>
#include <cmath>

#include "core/map/distance_field.h"

namespace dsloc {

ReferenceField::ReferenceField(const OccupancyGrid& window, double max_distance, int pyramid_levels)
    : max_distance_(max_distance), levels_(pyramid_levels) {
  pyramid_.resize(static_cast<std::size_t>(std::max(levels_, 0)));
  Rebuild(window);
}

void ReferenceField::Rebuild(const OccupancyGrid& window) {
  width_ = window.width();
  height_ = window.height();
  resolution_ = window.resolution();
  origin_ = window.origin().Translation();
  empty_ = window.CountOf(Cell::kOccupied) == 0;
  const DistanceField field(window);
  metres_.resize(field.cells().size());
  for (std::size_t i = 0; i < metres_.size(); ++i) {
    metres_[i] = static_cast<float>(
        std::min(static_cast<double>(field.cells()[i]) * resolution_, max_distance_));
  }
  // Level h from level h - 1: the minimum of the four half-size blocks, a row pass then a column
  // pass over arrays padded with the cap.
  const float cap = static_cast<float>(max_distance_);
  for (int h = 1; h <= levels_; ++h) {
    const int half = 1 << (h - 1), pad = (1 << h) - 1, prev_pad = half - 1;
    const int w = width_ + pad, ht = height_ + pad;
    const int pw = width_ + prev_pad, ph = height_ + prev_pad;
    const float* prev = h == 1 ? metres_.data() : pyramid_[h - 2].data();
    auto read = [&](int i, int j) {  // previous level at stored index (i, j), the cap outside
      return i < 0 || j < 0 || i >= pw || j >= ph
                 ? cap
                 : prev[static_cast<std::size_t>(j) * static_cast<std::size_t>(pw) +
                        static_cast<std::size_t>(i)];
    };
    // Block starting at cell x <-> stored index x + pad; its halves start at x and x + half,
    // stored at x + prev_pad and x + half + prev_pad in the previous level.
    std::vector<float>& rows = rows_;  // same sizes at every rebuild: no new allocation
    rows.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(ph));
    for (int j = 0; j < ph; ++j) {
      for (int i = 0; i < w; ++i) {
        const int x = i - pad;
        rows[static_cast<std::size_t>(j) * w + i] =
            std::min(read(x + prev_pad, j), read(x + half + prev_pad, j));
      }
    }
    std::vector<float>& level = pyramid_[static_cast<std::size_t>(h - 1)];
    level.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(ht));
    for (int j = 0; j < ht; ++j) {
      const int y = j - pad, j0 = y + prev_pad, j1 = y + half + prev_pad;
      for (int i = 0; i < w; ++i) {
        const float a = j0 >= 0 && j0 < ph ? rows[static_cast<std::size_t>(j0) * w + i] : cap;
        const float b = j1 >= 0 && j1 < ph ? rows[static_cast<std::size_t>(j1) * w + i] : cap;
        level[static_cast<std::size_t>(j) * w + i] = std::min(a, b);
      }
    }
  }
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
