// Baseline reference ranges: ray marching (sphere tracing) on a Euclidean distance field.
// Source: range_libc "RM" (Walsh & Karaman, "CDDT: Fast Approximate 2D Ray Casting", ICRA 2018).
#pragma once

#include <optional>

#include "core/map/distance_field.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {
namespace raycast_internal {
struct MarchRay;
struct MarchField;
}  // namespace raycast_internal

// Steps along the ray by the distance-field value of the current cell (at least one cell) until it
// lands in an occupied cell, as range_libc's RM does. Error: the step is the distance between cell
// centres, so the march can overshoot a wall by up to about one cell and can jump a corner in
// grazing rays; measured against ExactRayCaster in tests/core/raycast/ray_cast_marching_test.cc and
// tools/bench/core_ray_cast_bench.cc (p99 about one cell).
// The ray is clipped to the grid with the double direction and marched with its float rounding.
// ScanBatch rotates per-beam unit vectors by one cos/sin per pose (angle sum) instead of one per
// beam, and clips them, eight beams per AVX-512 or four per AVX2 register where the CPU has it;
// it marches many rays at once (sixteen per AVX-512 or eight per AVX2 register, else in scalar
// lanes) so that their dependent steps overlap. Its ranges equal Range() bit for bit (a
// beam whose rounding is in doubt takes Range()'s cos/sin).
class MarchingRayCaster final : public RayCaster {
 public:
  explicit MarchingRayCaster(const OccupancyGrid& grid);
  std::string_view name() const override { return "marching"; }
  double Range(Vec2 origin, double angle, double max_range) const override;
  std::vector<double> ScanBatch(const std::vector<Pose2>& sensor_poses,
                                const BeamFan& fan) const override;
  std::size_t MemoryBytes() const override { return field_.cells().size() * sizeof(float); }

 private:
  // The ray from o_cells along the unit vector d, clipped in double precision, then rounded to
  // float for the march; nullopt when it misses the grid within max_cells.
  std::optional<raycast_internal::MarchRay> Clip(Vec2 o_cells, Vec2 d, double max_cells) const;
  raycast_internal::MarchField Field() const;

  double resolution_;
  GridFrame frame_;
  DistanceField field_;
};

}  // namespace dsloc
