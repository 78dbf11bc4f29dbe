// Exact reference ranges: cell-by-cell grid traversal (DDA) to the first occupied cell.
// Source: Amanatides & Woo (1987), "A Fast Voxel Traversal Algorithm for Ray Tracing".
#include "core/raycast/ray_cast_exact.h"

#include <algorithm>
#include <limits>

#include "core/common/laser_scan.h"

namespace dsloc {

ExactRayCaster::ExactRayCaster(const OccupancyGrid& grid)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_(grid.resolution()),
      frame_(grid),
      occupied_(grid.cells().size()) {
  for (std::size_t i = 0; i < occupied_.size(); ++i) {
    occupied_[i] = grid.cells()[i] == Cell::kOccupied ? 1 : 0;
  }
}

double ExactRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const Vec2 o = frame_.ToCells(origin);
  const double a = frame_.ToLocalAngle(angle);
  const Vec2 d{std::cos(a), std::sin(a)};
  const double t_max = max_range * frame_.inv_res();  // cells
  const auto span = ClipRayToBox(o, d, t_max, width_, height_);
  if (!span) return kNoReturn;
  // Entry point, then the classic incremental traversal (tMax / tDelta per axis).
  const double t_start = span->t0;
  const Vec2 p = o + t_start * d;
  int ix = std::clamp(static_cast<int>(std::floor(p.x)), 0, width_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor(p.y)), 0, height_ - 1);
  const int step_x = d.x > 0 ? 1 : -1, step_y = d.y > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = d.x != 0.0 ? std::abs(1.0 / d.x) : kInf;
  const double delta_y = d.y != 0.0 ? std::abs(1.0 / d.y) : kInf;
  double next_x = d.x != 0.0 ? t_start + ((d.x > 0 ? ix + 1 - p.x : p.x - ix) * delta_x) : kInf;
  double next_y = d.y != 0.0 ? t_start + ((d.y > 0 ? iy + 1 - p.y : p.y - iy) * delta_y) : kInf;
  double t_enter = t_start;
  while (t_enter <= span->t1) {
    if (occupied_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(ix)]) {
      return t_enter * resolution_;
    }
    if (next_x < next_y) {
      t_enter = next_x;
      next_x += delta_x;
      ix += step_x;
      if (ix < 0 || ix >= width_) break;
    } else {
      t_enter = next_y;
      next_y += delta_y;
      iy += step_y;
      if (iy < 0 || iy >= height_) break;
    }
  }
  return kNoReturn;
}

}  // namespace dsloc
