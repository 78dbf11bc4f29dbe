// Baseline reference ranges: ray marching (sphere tracing) on a Euclidean distance field.
// Source: range_libc RayMarching::calc_range (Walsh & Karaman 2018), re-derived here.
#include "core/raycast/ray_cast_marching.h"

#include <algorithm>
#include <cstdint>
#include <memory>

#include "core/common/laser_scan.h"
#include "core/raycast/internal/fan_rays.h"
#include "core/raycast/internal/march.h"

namespace dsloc {

MarchingRayCaster::MarchingRayCaster(const OccupancyGrid& grid)
    : resolution_(grid.resolution()), frame_(grid), field_(grid) {}

std::optional<raycast_internal::MarchRay> MarchingRayCaster::Clip(Vec2 o, Vec2 d,
                                                                  double max_cells) const {
  const auto span = ClipRayToBox(o, d, max_cells, field_.width(), field_.height());
  if (!span) return std::nullopt;
  return raycast_internal::ToMarchRay(o, d, span->t0, span->t1);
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
  // Beam j points at heading + j * increment: unit vectors of j * increment, rotated per pose
  // (internal/fan_rays.h: eight beams per AVX-512 or four per AVX2 register where the CPU has
  // it). A beam whose rotated ray might round unlike Range()'s (a few in 1000) takes Range()'s
  // cos/sin instead, so every range equals Range() bit for bit.
  std::vector<double> ux(beams), uy(beams);
  for (std::size_t j = 0; j < beams; ++j) {
    const double b = static_cast<double>(j) * fan.angle_increment;
    ux[j] = std::cos(b);
    uy[j] = std::sin(b);
  }
  const double angle_bound = std::abs(fan.angle_min) + std::abs(frame_.ToLocalAngle(0.0)) +
                             std::abs(static_cast<double>(beams) * fan.angle_increment);
  const double max_cells = fan.max_range * frame_.inv_res();
  const raycast_internal::FanClip clip{max_cells, static_cast<double>(field_.width()),
                                       static_cast<double>(field_.height())};
  std::vector<float> dx(beams), dy(beams), t0(beams), t1(beams);
  std::vector<std::uint8_t> ok((beams + 7) / 8);
  const raycast_internal::FanRays fan_rays{dx.data(), dy.data(), t0.data(), t1.data(), ok.data()};
  // Every ray of the batch that meets the grid, with its entry in `out`.
  const auto rays = std::make_unique_for_overwrite<raycast_internal::MarchRay[]>(total);
  const auto slots = std::make_unique_for_overwrite<std::size_t[]>(total);
  std::size_t count = 0;
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    const Pose2& p = sensor_poses[i];
    const Vec2 o = frame_.ToCells(p.Translation());
    const double heading = frame_.ToLocalAngle(p.theta + fan.angle_min);
    if (std::abs(p.theta) + angle_bound < 16.0) {
      raycast_internal::RotatedRays(o, {std::cos(heading), std::sin(heading)}, ux.data(), uy.data(),
                                    beams, clip, fan_rays);
    } else {
      std::fill(ok.begin(), ok.end(), std::uint8_t{0});
    }
    const float ox = static_cast<float>(o.x), oy = static_cast<float>(o.y);
    for (std::size_t j = 0; j < beams; ++j) {
      if ((ok[j / 8] >> (j % 8)) & 1u) {
        rays[count] = {ox, oy, dx[j], dy[j], t0[j], t1[j]};
        slots[count++] = i * beams + j;
        continue;
      }
      const double a = frame_.ToLocalAngle(p.theta + fan.angle_min +
                                           static_cast<double>(j) * fan.angle_increment);
      if (const auto r = Clip(o, {std::cos(a), std::sin(a)}, max_cells)) {
        rays[count] = *r;
        slots[count++] = i * beams + j;
      }
    }
  }
  // Marched in lanes (AVX-512 or AVX2 where the CPU has it): Range()'s ranges bit for bit.
  raycast_internal::March(Field(), rays.get(), slots.get(), count, out.data());
  return out;
}

}  // namespace dsloc
