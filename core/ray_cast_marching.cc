// Baseline reference ranges: ray marching (sphere tracing) on a Euclidean distance field.
// Source: range_libc RayMarching::calc_range (Walsh & Karaman 2018), re-derived here.
#include "core/ray_cast_marching.h"

#include "core/laser_scan.h"

namespace dsloc {

MarchingRayCaster::MarchingRayCaster(const OccupancyGrid& grid)
    : resolution_(grid.resolution()), frame_(grid), field_(grid) {}

double MarchingRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const Vec2 o = frame_.ToCells(origin);
  const double a = frame_.ToLocalAngle(angle);
  const float dx = static_cast<float>(std::cos(a)), dy = static_cast<float>(std::sin(a));
  const auto span =
      ClipRayToBox(o, {dx, dy}, max_range * frame_.inv_res(), field_.width(), field_.height());
  if (!span) return kNoReturn;
  const float ox = static_cast<float>(o.x), oy = static_cast<float>(o.y);
  const float t_end = static_cast<float>(span->t1);
  const int w = field_.width(), h = field_.height();
  float t = static_cast<float>(span->t0);
  while (t <= t_end) {
    const int x = static_cast<int>(ox + t * dx), y = static_cast<int>(oy + t * dy);
    if (x < 0 || y < 0 || x >= w || y >= h) break;
    const float d = field_.AtCells(x, y);
    if (d <= 0.0f) return static_cast<double>(t) * resolution_;
    t += std::max(d, 1.0f);
  }
  return kNoReturn;
}

}  // namespace dsloc
