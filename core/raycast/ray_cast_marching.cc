// Baseline reference ranges: ray marching (sphere tracing) on a Euclidean distance field.
// Source: range_libc RayMarching::calc_range (Walsh & Karaman 2018), re-derived here.
#include "core/raycast/ray_cast_marching.h"

#include <algorithm>

#include "core/common/laser_scan.h"
#include "core/raycast/internal/march.h"

namespace dsloc {

MarchingRayCaster::MarchingRayCaster(const OccupancyGrid& grid)
    : resolution_(grid.resolution()), frame_(grid), field_(grid) {}

raycast_internal::MarchRay MarchingRayCaster::ToFloat(Vec2 o, Vec2 d, const RaySpan& span) {
  return {static_cast<float>(o.x), static_cast<float>(o.y),     static_cast<float>(d.x),
          static_cast<float>(d.y), static_cast<float>(span.t0), static_cast<float>(span.t1)};
}

std::optional<raycast_internal::MarchRay> MarchingRayCaster::Clip(Vec2 o, Vec2 d,
                                                              double max_cells) const {
  const auto span = ClipRayToBox(o, d, max_cells, field_.width(), field_.height());
  if (!span) return std::nullopt;
  return ToFloat(o, d, *span);
}

raycast_internal::MarchField MarchingRayCaster::Field() const {
  return {field_.cells().data(), field_.width(), field_.height(), resolution_};
}

double MarchingRayCaster::Range(Vec2 origin, double angle, double max_range) const {
  const double a = frame_.ToLocalAngle(angle);
  auto ray = Clip(frame_.ToCells(origin), {std::cos(a), std::sin(a)}, max_range * frame_.inv_res());
  if (!ray) return kNoReturn;
  const raycast_internal::MarchField field = Field();
  for (;;) {
    if (const auto range = raycast_internal::MarchStep(field, *ray)) return *range;
  }
}

std::vector<double> MarchingRayCaster::ScanBatch(const std::vector<Pose2>& sensor_poses,
                                                 const BeamFan& fan) const {
  const std::size_t beams = static_cast<std::size_t>(std::max(fan.count, 0));
  const std::size_t total = sensor_poses.size() * beams;
  std::vector<double> out(total, kNoReturn);
  if (total == 0) return out;
  // Beam j points at heading + j * increment: unit vectors of j * increment, rotated per pose.
  // The rotated direction differs from Range()'s cos/sin of the summed angle by under 1e-14 (a
  // few roundings of angles below 16 rad and of values below 1), so the span it clips differs
  // by under 1e-11 relative where both components exceed 1e-3. Range() keeps floats of the
  // direction and of the span: where no float rounding boundary lies within the guards of those
  // values, both round alike; otherwise (a few beams in 1000) the beam takes Range()'s cos/sin.
  // So every range equals Range() bit for bit.
  constexpr double kDirectionGuard = 1e-13, kSpanGuard = 1e-10, kMinComponent = 1e-3;
  std::vector<Vec2> unit(beams);
  for (std::size_t j = 0; j < beams; ++j) {
    const double b = static_cast<double>(j) * fan.angle_increment;
    unit[j] = {std::cos(b), std::sin(b)};
  }
  const double angle_bound = std::abs(fan.angle_min) + std::abs(frame_.ToLocalAngle(0.0)) +
                             std::abs(static_cast<double>(beams) * fan.angle_increment);
  const auto rounds_alike = [](double v, double guard) {
    return static_cast<float>(v - guard) == static_cast<float>(v + guard);
  };
  const double max_cells = fan.max_range * frame_.inv_res();
  const double grid_w = field_.width(), grid_h = field_.height();
  // The span of ray o + t d in the grid as ClipRayToBox gives it (both components nonzero),
  // with two reciprocals instead of four divisions: within a few ulp, inside the span guard.
  const auto rotated_span = [&](Vec2 o, Vec2 d, RaySpan& span) {
    const double ix = 1.0 / d.x, iy = 1.0 / d.y;
    const double xa = -o.x * ix, xb = (grid_w - o.x) * ix;
    const double ya = -o.y * iy, yb = (grid_h - o.y) * iy;
    span.t0 = std::max({0.0, std::min(xa, xb), std::min(ya, yb)});
    span.t1 = std::min({max_cells, std::max(xa, xb), std::max(ya, yb)});
    return span.t1 - span.t0 > kSpanGuard * span.t1 &&
           rounds_alike(span.t0, kSpanGuard * span.t0) &&
           rounds_alike(span.t1, kSpanGuard * span.t1);
  };
  // Every ray of the batch that meets the grid, with its entry in `out`.
  std::vector<raycast_internal::MarchRay> rays;
  std::vector<std::size_t> slots;
  rays.reserve(total);
  slots.reserve(total);
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    const Pose2& p = sensor_poses[i];
    const Vec2 o = frame_.ToCells(p.Translation());
    const double heading = frame_.ToLocalAngle(p.theta + fan.angle_min);
    const Vec2 rot{std::cos(heading), std::sin(heading)};
    const bool rotate = std::abs(p.theta) + angle_bound < 16.0;
    for (std::size_t j = 0; j < beams; ++j) {
      const Vec2 d{rot.x * unit[j].x - rot.y * unit[j].y, rot.y * unit[j].x + rot.x * unit[j].y};
      RaySpan span;
      std::optional<raycast_internal::MarchRay> r;
      if (rotate && std::abs(d.x) >= kMinComponent && std::abs(d.y) >= kMinComponent &&
          rounds_alike(d.x, kDirectionGuard) && rounds_alike(d.y, kDirectionGuard) &&
          rotated_span(o, d, span)) {
        r = ToFloat(o, d, span);
      } else {
        const double a = frame_.ToLocalAngle(p.theta + fan.angle_min +
                                             static_cast<double>(j) * fan.angle_increment);
        r = Clip(o, {std::cos(a), std::sin(a)}, max_cells);
      }
      if (r) {
        rays.push_back(*r);
        slots.push_back(i * beams + j);
      }
    }
  }
  // Marched in lanes (AVX-512 or AVX2 where the CPU has it): Range()'s ranges bit for bit.
  raycast_internal::March(Field(), rays.data(), slots.data(), rays.size(), out.data());
  return out;
}

}  // namespace dsloc
