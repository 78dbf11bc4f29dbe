// Baseline reference ranges: ray marching (sphere tracing) on a Euclidean distance field.
// Source: range_libc "RM" (Walsh & Karaman, "CDDT: Fast Approximate 2D Ray Casting", ICRA 2018).
#pragma once

#include "core/distance_field.h"
#include "core/ray_caster.h"

namespace dsloc {

// Steps along the ray by the distance-field value of the current cell (at least one cell) until it
// lands in an occupied cell, as range_libc's RM does. Error: the step is the distance between cell
// centres, so the march can overshoot a wall by up to about one cell and can jump a corner in
// grazing rays; measured against ExactRayCaster in tests/core/ray_cast_marching_test.cc and
// tools/bench/core_ray_cast_bench.cc (p99 about one cell).
class MarchingRayCaster final : public RayCaster {
 public:
  explicit MarchingRayCaster(const OccupancyGrid& grid);
  std::string_view name() const override { return "marching"; }
  double Range(Vec2 origin, double angle, double max_range) const override;
  std::size_t MemoryBytes() const override { return field_.cells().size() * sizeof(float); }

 private:
  double resolution_;
  GridFrame frame_;
  DistanceField field_;
};

}  // namespace dsloc
