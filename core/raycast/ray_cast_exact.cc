// Exact reference ranges: cell-by-cell grid traversal (DDA) to the first occupied cell.
// Source: Amanatides & Woo (1987), "A Fast Voxel Traversal Algorithm for Ray Tracing".
#include "core/raycast/ray_cast_exact.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "core/common/laser_scan.h"
#include "core/raycast/internal/grid_walk.h"
#include "core/raycast/internal/walk_batch.h"

namespace dsloc {
namespace {

using raycast_internal::WalkRay;

// The walk of the ray from `origin` (map frame) along `angle`, clipped to the grid and to
// max_range, from its entry point; nullopt when it misses the grid.
std::optional<WalkRay> StartOf(const GridFrame& frame, const OccupancyMask& mask, Vec2 origin,
                               double angle, double max_range) {
  const Vec2 o = frame.ToCells(origin);
  const double a = frame.ToLocalAngle(angle);
  const Vec2 d{std::cos(a), std::sin(a)};
  const double t_max = max_range * frame.inv_res();  // cells
  const int w = mask.width(), h = mask.height();
  const auto span = ClipRayToBox(o, d, t_max, w, h);
  if (!span) return std::nullopt;
  const Vec2 p = o + span->t0 * d;
  const raycast_internal::GridWalk walk(p, d, span->t0,
                                        std::clamp(static_cast<long>(std::floor(p.x)), 0L, w - 1L),
                                        std::clamp(static_cast<long>(std::floor(p.y)), 0L, h - 1L));
  return WalkRay{walk.State(), span->t1};
}

raycast_internal::WalkGrid GridOf(const OccupancyMask& mask, double resolution) {
  return {mask.data(), mask.width(), mask.height(), resolution};
}

}  // namespace

ExactRayCaster::ExactRayCaster(const OccupancyGrid& grid)
    : resolution_(grid.resolution()), frame_(grid), mask_(grid) {}

double ExactRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const std::optional<WalkRay> ray = StartOf(frame_, mask_, origin, angle, max_range);
  return ray ? raycast_internal::WalkOne(GridOf(mask_, resolution_), *ray) : kNoReturn;
}

std::vector<double> ExactRayCaster::ScanBatch(const std::vector<Pose2>& sensor_poses,
                                              const BeamFan& fan) const {
  const std::size_t beams = static_cast<std::size_t>(std::max(fan.count, 0));
  std::vector<double> out(sensor_poses.size() * beams, kNoReturn);
  std::vector<WalkRay> rays;
  std::vector<std::size_t> slots;
  rays.reserve(out.size());
  slots.reserve(out.size());
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    const Pose2& p = sensor_poses[i];
    for (std::size_t j = 0; j < beams; ++j) {
      // The angle as RayCaster::ScanBatch sums it for Range().
      const double a = p.theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
      if (const auto ray = StartOf(frame_, mask_, p.Translation(), a, fan.max_range)) {
        rays.push_back(*ray);
        slots.push_back(i * beams + j);
      }
    }
  }
  raycast_internal::Walk(GridOf(mask_, resolution_), rays.data(), slots.data(), rays.size(),
                         out.data());
  return out;
}

}  // namespace dsloc
