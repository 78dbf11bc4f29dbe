// Exact reference ranges: cell-by-cell grid traversal (DDA) to the first occupied cell.
// Source: Amanatides & Woo (1987), "A Fast Voxel Traversal Algorithm for Ray Tracing".
#include "core/raycast/ray_cast_exact.h"

#include <algorithm>
#include <limits>

#include "core/common/laser_scan.h"
#include "core/raycast/internal/grid_walk.h"

namespace dsloc {

ExactRayCaster::ExactRayCaster(const OccupancyGrid& grid)
    : resolution_(grid.resolution()), frame_(grid), mask_(grid) {}

double ExactRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const Vec2 o = frame_.ToCells(origin);
  const double a = frame_.ToLocalAngle(angle);
  const Vec2 d{std::cos(a), std::sin(a)};
  const double t_max = max_range * frame_.inv_res();  // cells
  const int w = mask_.width(), h = mask_.height();
  const auto span = ClipRayToBox(o, d, t_max, w, h);
  if (!span) return kNoReturn;
  // Entry point, then the cell walk to the first occupied cell within the span.
  const Vec2 p = o + span->t0 * d;
  raycast_internal::GridWalk walk(p, d, span->t0,
                                  std::clamp(static_cast<long>(std::floor(p.x)), 0L, w - 1L),
                                  std::clamp(static_cast<long>(std::floor(p.y)), 0L, h - 1L));
  while (walk.t() <= span->t1) {
    if (mask_.At(walk.ix(), walk.iy())) return walk.t() * resolution_;
    walk.Step();
    if (!mask_.Inside(walk.ix(), walk.iy())) break;
  }
  return kNoReturn;
}

}  // namespace dsloc
